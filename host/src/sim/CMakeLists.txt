# --- Virtual camera and camera server (scanhost_sim_camera) ----------------------------------
# The scene on the platter, its software renderer, exposures (blur, noise, JPEG), what each
# capture truly saw, and the network camera server of protocol/CAMERA.md.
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
  render_texture.cpp
  render_exposure.cpp
  render_camera.cpp
  capture_truth.cpp
  camera_server.cpp)
target_include_directories(scanhost_sim_camera PUBLIC ${SCANHOST_SRC})
target_include_directories(scanhost_sim_camera SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(scanhost_sim_camera PUBLIC opencv_core opencv_imgproc opencv_imgcodecs
                      TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json ${PCL_LIBRARIES}
                      scanhost_camera scanhost_profile scanhost_scanfolder OpenSSL::Crypto ZLIB::ZLIB)

# --- Simulated turntable (scanhost_sim) --------------------------------------------------------
# Platter physics, the host-built firmware core on a simulated HAL (or the real .elf in simavr),
# the pty and fault injection; the simulated scanner `scan --sim` runs in process.
add_library(scanhost_sim STATIC
  platter_physics.cpp
  platter_history.cpp
  serial_faults.cpp
  sim_hal.cpp
  simulator.cpp
  simulator_avr.cpp
  simulator_pty.cpp
  simulated_scanner.cpp)
target_include_directories(scanhost_sim PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_sim PUBLIC scanhost_profile scanhost_sim_camera firmware_core
                      $<TARGET_NAME_IF_EXISTS:turntable_simavr>)
target_compile_definitions(scanhost_sim PRIVATE
  $<$<TARGET_EXISTS:turntable_simavr>:SCANNER_HAVE_SIMAVR>)
