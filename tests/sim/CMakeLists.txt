# The simulated turntable: platter physics, the faulty wire, the simulator over its pty (through
# the host's real serial and board code), `scanhost sim` and the real-binary mode.
add_executable(sim_platter_tests platter_test.cpp serial_faults_test.cpp)
target_link_libraries(sim_platter_tests PRIVATE scanhost_sim GTest::gtest_main)
scanner_gtest(sim_platter_tests unit)

add_executable(sim_simulator_tests simulator_test.cpp)
target_link_libraries(sim_simulator_tests PRIVATE scanhost_sim scanhost_board GTest::gtest_main)
target_compile_definitions(sim_simulator_tests PRIVATE MACHINE_PROFILE_PATH="${MACHINE_PROFILE}")
scanner_gtest(sim_simulator_tests integration PROPERTIES TIMEOUT 60)

# The real-binary mode in process (skips without turntable.elf and libsimavr).
set(sim_elf "")
if(SCANNER_HAVE_FIRMWARE AND SCANNER_HAVE_SIMAVR)
  set(sim_elf ${FIRMWARE_ELF})
endif()
add_executable(sim_real_binary_tests real_binary_test.cpp)
target_link_libraries(sim_real_binary_tests PRIVATE scanhost_sim scanhost_board GTest::gtest_main)
target_compile_definitions(sim_real_binary_tests PRIVATE
  FIRMWARE_ELF_PATH="${sim_elf}" MACHINE_PROFILE_PATH="${MACHINE_PROFILE}")
if(sim_elf)
  add_dependencies(sim_real_binary_tests firmware-avr)
endif()
scanner_gtest(sim_real_binary_tests integration PROPERTIES TIMEOUT 60)

# `scanhost sim` as a child process.
add_executable(sim_command_tests sim_command_test.cpp)
target_link_libraries(sim_command_tests PRIVATE scanhost_sim scanhost_board GTest::gtest_main)
target_compile_definitions(sim_command_tests PRIVATE
  SCANHOST_PATH="$<TARGET_FILE:scanhost>" MACHINE_PROFILE_PATH="${MACHINE_PROFILE}")
add_dependencies(sim_command_tests scanhost)
scanner_gtest(sim_command_tests integration PROPERTIES TIMEOUT 60)

add_test(NAME scanhost_sim_bad_rate_fails COMMAND scanhost sim --drop 2)
set_tests_properties(scanhost_sim_bad_rate_fails PROPERTIES LABELS integration WILL_FAIL ON)
add_test(NAME scanhost_sim_link_over_a_file_fails
  COMMAND scanhost sim --no-camera --link ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
set_tests_properties(scanhost_sim_link_over_a_file_fails PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "exists and is not a symbolic link")
