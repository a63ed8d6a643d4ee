# Capture: the scan loop, shot checks, the scan folder writer, the turntable with reconnects,
# progress, and the `scan` / `board` subcommands built on them.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(OpenSSL REQUIRED)
find_package(JPEG REQUIRED)  # shot checks: scaled, strict decoding
find_package(nlohmann_json CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_library(scanhost_config STATIC ../config/scan_config.cpp)
target_include_directories(scanhost_config PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_config PRIVATE tomlplusplus::tomlplusplus)

add_library(scanhost_capture STATIC
  camera_factory.cpp port_choice.cpp progress.cpp scan_loop.cpp scan_writer.cpp shot_check.cpp turntable.cpp)
target_include_directories(scanhost_capture PUBLIC ${SCANHOST_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanhost_capture
  PUBLIC scanhost_board scanhost_camera scanhost_config scanhost_util nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs OpenSSL::Crypto JPEG::JPEG)

add_library(scanhost_scan_commands STATIC ../app/scan_command.cpp ../app/scan_sim.cpp
  ../app/board_command.cpp)
target_link_libraries(scanhost_scan_commands
  PUBLIC scanhost_capture scanhost_profile scanhost_serial CLI11::CLI11
  PRIVATE scanhost_sfm_commands scanhost_sim)
target_compile_definitions(scanhost_scan_commands PRIVATE
  SCANNER_DEFAULT_PROFILE="${MACHINE_PROFILE}" SCANNER_DATA_DIR="${SCANNER_DATA_DIR}")
target_link_libraries(scanhost PRIVATE scanhost_scan_commands)
