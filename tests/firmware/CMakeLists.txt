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
gtest_discover_tests(firmware_core_tests)
