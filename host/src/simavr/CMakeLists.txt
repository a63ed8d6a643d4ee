# The real firmware image in simavr: the harness library (the simulator links it too), the
# turntable-simavr program (UART0 on a pty) and the bench-firmware benchmark.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR IMPORTED_TARGET simavr)
if(NOT SIMAVR_FOUND)
  message(WARNING "libsimavr not found: the simavr harness, its tests and bench-firmware are "
                  "skipped (install simavr libsimavr-dev libelf-dev, or run scripts/install-deps.sh)")
  set(SCANNER_HAVE_SIMAVR OFF PARENT_SCOPE)
  return()
endif()
set(SCANNER_HAVE_SIMAVR ON PARENT_SCOPE)

add_library(turntable_simavr STATIC
  simulated_board.cpp
  board_wiring.cpp
  pty_bridge.cpp
  signals.cpp
  wire_console.cpp)
target_include_directories(turntable_simavr PUBLIC ${SCANHOST_SRC})
target_link_libraries(turntable_simavr PUBLIC PkgConfig::SIMAVR scanner_protocol scanhost_board)

find_package(CLI11 CONFIG REQUIRED)
add_executable(turntable-simavr main.cpp)
target_link_libraries(turntable-simavr PRIVATE turntable_simavr CLI11::CLI11)

# bench-firmware: figures of the real .elf (docs/benchmarks.md). The program is built
# with everything (so CI compiles it); only the bench-firmware target runs it.
add_executable(turntable-simavr-bench bench_firmware.cpp)
target_link_libraries(turntable-simavr-bench PRIVATE turntable_simavr scanhost_util CLI11::CLI11)
if(SCANNER_HAVE_FIRMWARE)
  find_program(AVR_SIZE avr-size)
  add_custom_target(bench-firmware
    COMMAND turntable-simavr-bench --elf ${FIRMWARE_ELF} --avr-size ${AVR_SIZE}
    DEPENDS turntable-simavr-bench firmware-avr
    COMMENT "bench-firmware: the real turntable.elf in simavr"
    USES_TERMINAL)
endif()
