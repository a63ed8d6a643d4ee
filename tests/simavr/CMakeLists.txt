# The real turntable.elf in the simavr harness (host/src/simavr): protocol, motion, alarms,
# watchdog and the pty path. The decoding of the pins is tested on its own, without firmware.
if(NOT SCANNER_HAVE_SIMAVR)
  # Shown as skipped (not passed) in the CTest summary, with the reason in the log.
  add_test(NAME simavr_tests_skipped
    COMMAND ${CMAKE_COMMAND} -E echo "SKIP: libsimavr (simavr, libsimavr-dev, libelf-dev) not found")
  set_tests_properties(simavr_tests_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:" LABELS integration)
  return()
endif()

add_executable(simavr_tests
  board_fixture.cpp
  signals_test.cpp
  harness_test.cpp
  protocol_test.cpp
  motion_test.cpp
  safety_test.cpp
  outputs_test.cpp
  inputs_test.cpp
  pty_test.cpp)
target_link_libraries(simavr_tests PRIVATE turntable_simavr scanhost_board scanhost_serial GTest::gtest_main)
if(SCANNER_HAVE_FIRMWARE)
  # The .elf of this tree, built by the firmware-avr target before the tests run.
  target_compile_definitions(simavr_tests PRIVATE SCANNER_FIRMWARE_ELF="${FIRMWARE_ELF}")
endif()
# probe/probe.c: a small AVR program for the harness's own tests (PWM, coils, UART, watchdog).
find_program(AVR_GCC avr-gcc)
if(AVR_GCC)
  set(PROBE_ELF ${CMAKE_CURRENT_BINARY_DIR}/probe.elf)
  add_custom_command(OUTPUT ${PROBE_ELF}
    COMMAND ${AVR_GCC} -mmcu=atmega328p -Os -DF_CPU=16000000UL -Wall -Wextra -Werror
            -o ${PROBE_ELF} ${CMAKE_CURRENT_SOURCE_DIR}/probe/probe.c
    DEPENDS probe/probe.c
    COMMENT "probe.elf for the simavr harness tests")
  add_custom_target(simavr-probe ALL DEPENDS ${PROBE_ELF})
  add_dependencies(simavr_tests simavr-probe)
  target_compile_definitions(simavr_tests PRIVATE SCANNER_PROBE_ELF="${PROBE_ELF}")
endif()
# signals_test.cpp decodes synthetic pin patterns without simavr: unit.
scanner_gtest(simavr_tests integration UNIT StepCounter.* DutyMeter.* IntervalJitter.*
  TEST_PREFIX "simavr." PROPERTIES TIMEOUT 60)

# turntable-simavr as a user meets it: runs the image on a pty, refuses what is not one.
if(SCANNER_HAVE_FIRMWARE)
  add_test(NAME simavr.cli_runs_the_firmware_on_a_pty
    COMMAND turntable-simavr --elf ${FIRMWARE_ELF} --fast --seconds 0.2)
  set_tests_properties(simavr.cli_runs_the_firmware_on_a_pty PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "pty=/dev/pts/[0-9]+.*cycles=320[0-9][0-9][0-9][0-9] seconds=0.20[0-9]* resets=0")
endif()
add_test(NAME simavr.cli_refuses_a_file_that_is_not_an_image
  COMMAND turntable-simavr --elf ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --fast --seconds 0.1)
set_tests_properties(simavr.cli_refuses_a_file_that_is_not_an_image PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "turntable-simavr: .*is not an AVR ELF image")
add_test(NAME simavr.cli_refuses_a_missing_image COMMAND turntable-simavr --elf /nonexistent/turntable.elf)
set_tests_properties(simavr.cli_refuses_a_missing_image PROPERTIES LABELS integration WILL_FAIL ON)
