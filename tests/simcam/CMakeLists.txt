# The virtual camera (renderer, exposures, ground truth) and the network camera protocol.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
add_executable(simcam_tests
  render_test.cpp
  exposure_test.cpp
  ground_truth_test.cpp
  network_camera_test.cpp
  camera_faults_test.cpp)
target_link_libraries(simcam_tests PRIVATE scanhost_sim_camera opencv_features2d GTest::gtest_main)
target_compile_definitions(simcam_tests PRIVATE SCANNER_DATA_DIR="${SCANNER_DATA_DIR}")
gtest_discover_tests(simcam_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS simcam)
