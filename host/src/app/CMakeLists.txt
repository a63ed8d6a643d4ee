# Every subcommand's command line, and the scanhost executable.
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
add_library(scanhost_app STATIC
  board_command.cpp export_command.cpp number_flags.cpp ports_command.cpp reconstruct_command.cpp
  report_command.cpp scan_command.cpp   selfcheck.cpp sim_command.cpp sim_flags.cpp)
target_include_directories(scanhost_app PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_app PUBLIC scanhost_pipeline scanhost_capture scanhost_sim
  scanhost_profile scanhost_serial scanhost_util scanner_protocol CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(scanhost_app PRIVATE
  SCANNER_DEFAULT_PROFILE="${MACHINE_PROFILE}"
  SCANNER_DATA_DIR="${SCANNER_DATA_DIR}"
  SCANNER_PROJECT_DATA_DIR="${SCANNER_PROJECT_DATA_DIR}"
  SCANNER_FIRMWARE_HEX="${FIRMWARE_HEX}")

add_executable(scanhost main.cpp)
target_link_libraries(scanhost PRIVATE scanhost_app)
target_compile_definitions(scanhost PRIVATE SCANHOST_VERSION="${PROJECT_VERSION}")
# build/host/scanhost, where the scripts and docs say it is.
set_target_properties(scanhost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/host)
