# Turntable 3D scanner: one build for the host program, the shared protocol code,
# the tests and (through a cross build) the ATmega328P firmware.
cmake_minimum_required(VERSION 3.25)
project(turntable_scanner VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SCANNER_WERROR "Treat compiler warnings as errors" OFF)
option(SCANNER_SANITIZE "Build host code with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCANNER_BUILD_FIRMWARE "Cross-build the AVR firmware when avr-gcc is installed" ON)
option(SCANNER_BUILD_TESTS "Build the GoogleTest suites and register them with CTest" ON)
set(SCANNER_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Reference data kept outside the repository (the Middlebury rings) used by tests")
# The project's own data (the bunny mesh), in the repository.
set(SCANNER_PROJECT_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
set(FLASH_PORT "/dev/ttyACM0" CACHE STRING "Serial port of the board for the flash target")
set(MACHINE_PROFILE "${CMAKE_SOURCE_DIR}/mechanics/profile/turntable.toml" CACHE FILEPATH
    "Machine profile from which the firmware defaults are generated")
set(MACHINE_DEFAULTS_DIR "${CMAKE_BINARY_DIR}/generated")

add_compile_options(-Wall -Wextra)
if(SCANNER_WERROR)
  add_compile_options(-Werror)
endif()
if(SCANNER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's flow analysis gives false maybe-uninitialized warnings under ASan (in <regex>,
  # <functional>); the release build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  # Line tables are all a sanitizer's report needs (file:line per frame); full debug info made
  # the Ceres and Eigen files compile a third slower and the objects five times larger.
  add_compile_options(-g1)
  # Eigen allocates aligned buffers by hand under ASan (its glibc shortcut is off there), while
  # Debian's PCL, built without it, frees the point buffers it is handed with free(). glibc's
  # malloc aligns to 16 bytes, as Eigen needs without AVX: allocate as PCL does, everywhere (one
  # file alone is not enough: the linker keeps one copy of Eigen's inline allocator).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# The real firmware: a separate CMake project configured with the avr-gcc toolchain (below).
find_program(AVR_GXX avr-g++)
set(FIRMWARE_DIR "${CMAKE_BINARY_DIR}/firmware-avr")
set(FIRMWARE_ELF "${FIRMWARE_DIR}/turntable.elf")
set(FIRMWARE_HEX "${FIRMWARE_DIR}/turntable.hex")
if(SCANNER_BUILD_FIRMWARE AND AVR_GXX)
  set(SCANNER_HAVE_FIRMWARE ON)
else()
  message(WARNING "avr-g++ not found: the firmware cross build is skipped "
                  "(install gcc-avr avr-libc binutils-avr, or run scripts/install-deps.sh)")
  set(SCANNER_HAVE_FIRMWARE OFF)
endif()

add_subdirectory(protocol)
add_subdirectory(host)       # also generates machine_defaults.h from the machine profile
add_subdirectory(firmware)   # host build of the board-independent firmware core
add_subdirectory(mechanics)  # machine.scad from the profile; the mechanics-stl target
add_dependencies(firmware_core machine-defaults)

# The real firmware image, built by its own CMake project with the avr-gcc toolchain.
if(SCANNER_HAVE_FIRMWARE)
  include(ExternalProject)
  ExternalProject_Add(firmware-avr
    SOURCE_DIR "${CMAKE_SOURCE_DIR}/firmware"
    BINARY_DIR "${FIRMWARE_DIR}"
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/firmware/cmake/avr-gcc.cmake
      -DCMAKE_BUILD_TYPE=MinSizeRel
      -DSCANNER_WERROR=${SCANNER_WERROR}
      -DMACHINE_DEFAULTS_DIR=${MACHINE_DEFAULTS_DIR}
    DEPENDS machine-defaults
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS "${FIRMWARE_ELF}" "${FIRMWARE_HEX}")
  add_custom_target(flash
    COMMAND avrdude -c arduino -p m328p -b 115200 -P ${FLASH_PORT} -D -U flash:w:${FIRMWARE_HEX}:i
    DEPENDS firmware-avr
    COMMENT "Flashing ${FIRMWARE_HEX} to ${FLASH_PORT}"
    USES_TERMINAL)
endif()

if(SCANNER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
