# Capture: the scan loop, shot checks, the turntable session with reconnects, progress.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(JPEG REQUIRED)  # shot checks: scaled, strict decoding
find_package(nlohmann_json CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
add_library(scanhost_capture STATIC
  board_alarm.cpp camera_factory.cpp port_choice.cpp progress.cpp scan_loop.cpp shot_check.cpp
  turntable.cpp)
target_include_directories(scanhost_capture PUBLIC ${SCANHOST_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanhost_capture
  PUBLIC scanhost_board scanhost_camera scanhost_config scanhost_scanfolder scanhost_util
         nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs JPEG::JPEG)
