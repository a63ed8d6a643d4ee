# Structure from motion: unit tests (fast) and COLMAP runs on the Middlebury rings (label slow).
add_executable(sfm_tests
  turntable_test.cpp masks_test.cpp colmap_test.cpp metrics_test.cpp)
target_link_libraries(sfm_tests PRIVATE scanhost_sfm_commands GTest::gtest_main)
target_compile_definitions(sfm_tests PRIVATE SCANNER_DATA_DIR="${SCANNER_DATA_DIR}")
gtest_discover_tests(sfm_tests PROPERTIES TIMEOUT 120)

add_executable(sfm_middlebury_tests middlebury_test.cpp)
target_link_libraries(sfm_middlebury_tests PRIVATE scanhost_sfm_commands GTest::gtest_main)
target_compile_definitions(sfm_middlebury_tests PRIVATE SCANNER_DATA_DIR="${SCANNER_DATA_DIR}")
gtest_discover_tests(sfm_middlebury_tests PROPERTIES LABELS slow TIMEOUT 300)

# bench-sfm: the sparse stage against plain COLMAP on the Middlebury rings (16 images each; no
# 80-image scan is in the reference data yet). Not part of `all`.
add_executable(bench_sfm EXCLUDE_FROM_ALL bench_sfm.cpp)
target_link_libraries(bench_sfm PRIVATE scanhost_sfm_commands)
set(middlebury ${SCANNER_DATA_DIR}/middlebury)
add_custom_target(bench-sfm
  COMMAND bench_sfm ${middlebury}/templeSparseRing ${middlebury}/templeSparseRing/templeSR_ang.txt
          ${middlebury}/templeSparseRing/templeSR_par.txt templeSparseRing
  COMMAND bench_sfm ${middlebury}/dinoSparseRing ${middlebury}/dinoSparseRing/dinoSR_ang.txt
          ${middlebury}/dinoSparseRing/dinoSR_par.txt dinoSparseRing
  DEPENDS bench_sfm USES_TERMINAL
  COMMENT "bench-sfm: scanhost's sparse stage vs plain COLMAP")
