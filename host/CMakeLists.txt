# scanhost, the Linux command-line host: one library per module under src/, one executable.
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)

find_package(tomlplusplus CONFIG REQUIRED)

add_library(scanhost_util STATIC src/util/process.cpp src/util/text_file.cpp)
target_include_directories(scanhost_util PUBLIC src)

add_library(scanhost_profile STATIC src/profile/machine_profile.cpp)
target_include_directories(scanhost_profile PUBLIC src)
target_link_libraries(scanhost_profile PUBLIC tomlplusplus::tomlplusplus)

# The firmware's defaults come from the machine profile: one source, two consumers.
add_executable(make-machine-defaults src/profile/make_machine_defaults.cpp)
target_link_libraries(make-machine-defaults PRIVATE scanhost_profile)
add_custom_command(OUTPUT ${MACHINE_DEFAULTS_DIR}/machine_defaults.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MACHINE_DEFAULTS_DIR}
  COMMAND make-machine-defaults ${MACHINE_PROFILE} ${MACHINE_DEFAULTS_DIR}/machine_defaults.h
  DEPENDS make-machine-defaults ${MACHINE_PROFILE}
  COMMENT "machine_defaults.h from ${MACHINE_PROFILE}")
add_custom_target(machine-defaults DEPENDS ${MACHINE_DEFAULTS_DIR}/machine_defaults.h)

add_library(scanhost_serial STATIC src/serial/serial_port.cpp src/serial/pty_port.cpp)
target_include_directories(scanhost_serial PUBLIC src)
target_link_libraries(scanhost_serial PUBLIC PkgConfig::LIBSERIALPORT)

add_library(scanhost_board STATIC src/board/board_line.cpp src/board/board_client.cpp)
target_include_directories(scanhost_board PUBLIC src)
target_link_libraries(scanhost_board PUBLIC scanhost_serial scanner_protocol)

add_library(scanhost_app STATIC src/app/selfcheck.cpp src/app/ports_command.cpp)
target_include_directories(scanhost_app PUBLIC src)
target_link_libraries(scanhost_app PUBLIC scanhost_util scanhost_profile scanhost_serial scanner_protocol CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(scanhost_app PRIVATE
  SCANNER_DATA_DIR="${SCANNER_DATA_DIR}"
  SCANNER_FIRMWARE_HEX="${CMAKE_BINARY_DIR}/firmware-avr/turntable.hex")

add_executable(scanhost src/app/main.cpp)
target_link_libraries(scanhost PRIVATE scanhost_app CLI11::CLI11)
target_compile_definitions(scanhost PRIVATE SCANHOST_VERSION="${PROJECT_VERSION}")

# Every module with its own CMakeLists.txt under src/ (camera, sfm, sim, mvs, cloud, scan, ...)
# adds its library there; the order does not matter to CMake's target links.
set(SCANHOST_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src)
file(GLOB module_lists CONFIGURE_DEPENDS ${SCANHOST_SRC}/*/CMakeLists.txt)
foreach(list ${module_lists})
  get_filename_component(module_dir ${list} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()
