# Unit tests of the board-independent firmware core on the host, on a fake HAL.
add_executable(firmware_core_tests
  fake_hal.cpp
  test_board.cpp
  command_test.cpp
  config_test.cpp
  machine_test.cpp
  planner_test.cpp
  stepper_test.cpp
  safety_test.cpp
  dcmotor_test.cpp)
target_include_directories(firmware_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(firmware_core_tests PRIVATE firmware_core GTest::gtest_main)
scanner_gtest(firmware_core_tests unit)

# The real image's step ISR: nothing it can reach divides (the planner's divisions stay in the
# main loop). The second test runs the same check from planner::fill, which does divide, so a
# check that cannot fail would be noticed.
find_program(AVR_OBJDUMP avr-objdump)
if(SCANNER_HAVE_FIRMWARE AND AVR_OBJDUMP)
  add_test(NAME firmware_step_isr_has_no_division
    COMMAND ${CMAKE_COMMAND} -DAVR_OBJDUMP=${AVR_OBJDUMP} -DELF=${FIRMWARE_ELF}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/isr_no_division.cmake)
  set_tests_properties(firmware_step_isr_has_no_division PROPERTIES LABELS integration)
  add_test(NAME firmware_isr_division_check_sees_the_planner
    COMMAND ${CMAKE_COMMAND} -DAVR_OBJDUMP=${AVR_OBJDUMP} -DELF=${FIRMWARE_ELF}
            -DENTRY=^_ZN7planner4fill -P ${CMAKE_CURRENT_SOURCE_DIR}/isr_no_division.cmake)
  set_tests_properties(firmware_isr_division_check_sees_the_planner PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "_ZN7planner4fill[A-Za-z0-9_]* reaches __[a-z]*div")
endif()
