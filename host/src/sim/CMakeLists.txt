# --- Virtual camera and camera server (scanhost_sim_camera) ----------------------------------
# The scene on the platter, its software renderer, exposures (blur, noise, JPEG), ground truth,
# and the network camera server of protocol/CAMERA.md.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(TBB CONFIG REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common io)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)
add_library(scanhost_sim_camera STATIC
  scene.cpp
  scene_objects.cpp
  scene_ply.cpp
  scene_texture.cpp
  render.cpp
  render_exposure.cpp
  render_camera.cpp
  ground_truth.cpp
  camera_server.cpp)
target_include_directories(scanhost_sim_camera PUBLIC ${SCANHOST_SRC})
target_include_directories(scanhost_sim_camera SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(scanhost_sim_camera PUBLIC opencv_core opencv_imgproc opencv_imgcodecs
                      TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json ${PCL_LIBRARIES}
                      scanhost_camera scanhost_profile OpenSSL::Crypto ZLIB::ZLIB)
# --- end of the virtual camera block ---------------------------------------------------------
