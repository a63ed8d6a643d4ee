# The virtual camera (renderer, exposures, ground truth) and the network camera protocol.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
add_executable(simcam_tests
  render_test.cpp
  render_texture_test.cpp
  exposure_test.cpp
  ground_truth_test.cpp
  network_camera_test.cpp
  hostile_camera_test.cpp
  camera_faults_test.cpp
  camera_model_test.cpp)
target_link_libraries(simcam_tests PRIVATE scanhost_sim_camera opencv_features2d GTest::gtest_main)
target_compile_definitions(simcam_tests PRIVATE SCANNER_MACHINE_PROFILE="${MACHINE_PROFILE}")
# Servers and clients are threads of the test over loopback TCP. The fault-rate test waits out
# about 16 reply timeouts of 250 ms: integration.
scanner_gtest(simcam_tests unit INTEGRATION CameraFaults.EachFaultHappensAtItsRate
  DISCOVERY_TIMEOUT 60)

# bench-simcam: build it in a Release tree for figures that mean anything. Not part of `all`.
add_executable(bench_simcam EXCLUDE_FROM_ALL bench_simcam.cpp)
target_link_libraries(bench_simcam PRIVATE scanhost_sim_camera)
target_compile_definitions(bench_simcam PRIVATE SCANNER_MACHINE_PROFILE="${MACHINE_PROFILE}")
add_custom_target(bench-simcam COMMAND bench_simcam DEPENDS bench_simcam USES_TERMINAL
  COMMENT "bench-simcam: row spans vs bounding box, all cores vs one, blur, capture, TCP")
