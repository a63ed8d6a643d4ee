# The virtual camera (renderer, exposures, ground truth) and the network camera protocol.
add_executable(simcam_tests
  render_test.cpp)
target_link_libraries(simcam_tests PRIVATE scanhost_sim_camera GTest::gtest_main)
target_compile_definitions(simcam_tests PRIVATE SCANNER_DATA_DIR="${SCANNER_DATA_DIR}")
gtest_discover_tests(simcam_tests DISCOVERY_TIMEOUT 60)
