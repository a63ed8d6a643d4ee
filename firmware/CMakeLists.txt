# The ATmega328P firmware. Two ways in:
#  - as a subdirectory of the top-level (host) build: the board-independent core under src/
#    becomes the library `firmware_core`, for unit tests and the simulator;
#  - as its own project with cmake/avr-gcc.cmake (the top level drives this through
#    ExternalProject): the real turntable.elf and turntable.hex, size-checked.
cmake_minimum_required(VERSION 3.25)
if(NOT CMAKE_CROSSCOMPILING)
  project(turntable_firmware_core LANGUAGES CXX)
else()
  project(turntable_firmware LANGUAGES C CXX)
endif()

set(PROTOCOL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../protocol")
set(CORE_SOURCES
  src/command.cpp
  src/config_command.cpp
  src/dcmotor.cpp
  src/drive.cpp
  src/firmware.cpp
  src/homing.cpp
  src/machine.cpp
  src/planner.cpp
  src/report.cpp
  src/safety.cpp
  src/serial_queue.cpp
  src/settings.cpp
  src/stepper.cpp)

if(NOT CMAKE_CROSSCOMPILING)
  add_library(firmware_core STATIC ${CORE_SOURCES})
  target_include_directories(firmware_core PUBLIC src ${MACHINE_DEFAULTS_DIR})
  target_link_libraries(firmware_core PUBLIC scanner_protocol)
  set_target_properties(firmware_core PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
  return()
endif()

option(SCANNER_WERROR "Treat compiler warnings as errors" OFF)
set(MACHINE_DEFAULTS_DIR "" CACHE PATH "Folder of the generated machine_defaults.h")
if(NOT EXISTS "${MACHINE_DEFAULTS_DIR}/machine_defaults.h")
  message(FATAL_ERROR "machine_defaults.h not found in '${MACHINE_DEFAULTS_DIR}': build from the top level")
endif()
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_EXTENSIONS ON)  # avr-libc's headers use GNU extensions
add_compile_options(-Wall -Wextra)
if(SCANNER_WERROR)
  add_compile_options(-Werror)
endif()

file(GLOB PROTOCOL_SOURCES CONFIGURE_DEPENDS "${PROTOCOL_DIR}/src/protocol/*.cpp")
file(GLOB AVR_SOURCES CONFIGURE_DEPENDS src/avr/*.cpp)
add_executable(turntable.elf ${CORE_SOURCES} ${AVR_SOURCES} ${PROTOCOL_SOURCES})
target_include_directories(turntable.elf PRIVATE src "${PROTOCOL_DIR}/src" "${MACHINE_DEFAULTS_DIR}")
add_custom_command(TARGET turntable.elf POST_BUILD
  COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom turntable.elf turntable.hex
  COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${AVR_SIZE} -DELF=turntable.elf
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check-size.cmake
  BYPRODUCTS turntable.hex
  COMMENT "turntable.hex and the firmware's size")
