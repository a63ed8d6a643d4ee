# The simulated turntable: platter physics, the faulty wire, the simulator over its pty (through
# the host's real serial and board code), `scanhost sim` and the real-binary mode.
add_executable(sim_platter_tests platter_test.cpp serial_faults_test.cpp)
target_link_libraries(sim_platter_tests PRIVATE scanhost_sim GTest::gtest_main)
gtest_discover_tests(sim_platter_tests)

add_executable(sim_simulator_tests simulator_test.cpp)
target_link_libraries(sim_simulator_tests PRIVATE scanhost_sim scanhost_board GTest::gtest_main)
target_compile_definitions(sim_simulator_tests PRIVATE MACHINE_PROFILE_PATH="${MACHINE_PROFILE}")
gtest_discover_tests(sim_simulator_tests PROPERTIES TIMEOUT 60)
