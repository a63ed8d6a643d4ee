# Cameras: every backend behind camera::Camera (camera/camera.h).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs videoio)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)
pkg_check_modules(LIBGPHOTO2 REQUIRED IMPORTED_TARGET libgphoto2)
add_library(scanhost_camera STATIC
  folder_camera.cpp
  gpio_shutter_camera.cpp
  camera_reply.cpp network_camera.cpp network_socket.cpp
  opencv_camera.cpp
  tethered_camera.cpp)
target_include_directories(scanhost_camera PUBLIC ${SCANHOST_SRC})
# The network camera (protocol/CAMERA.md): JSON headers, CRC-32 of the image.
target_link_libraries(scanhost_camera PUBLIC opencv_core opencv_imgcodecs opencv_videoio
  PkgConfig::LIBGPIOD PkgConfig::LIBGPHOTO2 nlohmann_json::nlohmann_json ZLIB::ZLIB scanner_protocol scanhost_util)
