# scanhost, the Linux command-line host: one library per module under src/, one executable.
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)

add_library(scanhost_util STATIC src/util/process.cpp)
target_include_directories(scanhost_util PUBLIC src)

add_library(scanhost_app STATIC src/app/selfcheck.cpp)
target_include_directories(scanhost_app PUBLIC src)
target_link_libraries(scanhost_app PUBLIC scanhost_util scanner_protocol PkgConfig::LIBSERIALPORT spdlog::spdlog)
target_compile_definitions(scanhost_app PRIVATE
  SCANNER_DATA_DIR="${SCANNER_DATA_DIR}"
  SCANNER_FIRMWARE_HEX="${CMAKE_BINARY_DIR}/firmware-avr/turntable.hex")

add_executable(scanhost src/app/main.cpp)
target_link_libraries(scanhost PRIVATE scanhost_app CLI11::CLI11)
target_compile_definitions(scanhost PRIVATE SCANHOST_VERSION="${PROJECT_VERSION}")
