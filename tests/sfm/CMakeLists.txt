# Structure from motion: unit tests (fast) and COLMAP runs on the Middlebury rings (label e2e).
add_executable(sfm_tests
  turntable_test.cpp turntable_adjustment_test.cpp masks_test.cpp colmap_test.cpp metrics_test.cpp)
target_link_libraries(sfm_tests PRIVATE scanhost_pipeline GTest::gtest_main)
# Three of them run COLMAP's model_converter or feature_extractor.
scanner_gtest(sfm_tests unit
  INTEGRATION ColmapModel.BinaryReaderReadsWhatColmapWrites ColmapModel.TruncatedFileIsNamed
              ColmapRunner.FailedStageNamesItselfAndQuotesTheLog
  PROPERTIES TIMEOUT 120)

add_executable(sfm_middlebury_tests middlebury_test.cpp)
target_link_libraries(sfm_middlebury_tests PRIVATE scanhost_pipeline GTest::gtest_main)
scanner_gtest(sfm_middlebury_tests e2e UNIT Middlebury.PlainFolderWithoutOutIsRefused
  PROPERTIES TIMEOUT 300)

# bench-sfm: the sparse stage against plain COLMAP on an 80-image scan rendered by the simulator
# (the issue's target) and on the Middlebury rings (16 images each). Not part of `all`.
set(middlebury ${SCANNER_DATA_DIR}/middlebury)
if(TARGET scanhost_sim_camera)
  add_executable(bench_sfm EXCLUDE_FROM_ALL bench_sfm.cpp sim_scan_writer.cpp)
  target_link_libraries(bench_sfm PRIVATE scanhost_pipeline scanhost_sim_camera)
  add_custom_target(bench-sfm
    COMMAND bench_sfm --sim 80
    COMMAND bench_sfm ${middlebury}/templeSparseRing ${middlebury}/templeSparseRing/templeSR_ang.txt
            ${middlebury}/templeSparseRing/templeSR_par.txt templeSparseRing
    COMMAND bench_sfm ${middlebury}/dinoSparseRing ${middlebury}/dinoSparseRing/dinoSR_ang.txt
            ${middlebury}/dinoSparseRing/dinoSR_par.txt dinoSparseRing
    DEPENDS bench_sfm USES_TERMINAL
    COMMENT "bench-sfm: scanhost's sparse stage vs plain COLMAP")
endif()

# A scan rendered by the simulator's virtual camera; built when that library is in the tree.
if(TARGET scanhost_sim_camera)
  add_executable(sfm_sim_tests sim_scan_test.cpp sim_scan_writer.cpp)
  target_link_libraries(sfm_sim_tests PRIVATE scanhost_pipeline scanhost_sim_camera report_browser
    GTest::gtest_main)
  scanner_gtest(sfm_sim_tests e2e PROPERTIES TIMEOUT 600)
else()
  add_test(NAME sfm_sim_scan_skipped COMMAND ${CMAKE_COMMAND} -E echo
    "SKIP: the simulator's renderer (library scanhost_sim_camera) is not in this build")
  set_tests_properties(sfm_sim_scan_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:" LABELS e2e)
endif()

# scanhost as the user meets it: a missing colmap names the package; bad input fails clearly.
if(EXISTS ${middlebury}/templeSparseRing)
  add_test(NAME sfm_cli_colmap_missing
    COMMAND scanhost reconstruct ${middlebury}/templeSparseRing --out
            ${CMAKE_CURRENT_BINARY_DIR}/cli-colmap-missing --colmap colmap-not-installed)
  set_tests_properties(sfm_cli_colmap_missing PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "not found in PATH: install COLMAP 3.8, Debian package colmap")
endif()
add_test(NAME sfm_cli_plain_folder_needs_out
  COMMAND scanhost reconstruct ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sfm_cli_plain_folder_needs_out PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "no images|give --out")
add_test(NAME sfm_cli_calibrate_without_model COMMAND scanhost calibrate ${CMAKE_CURRENT_SOURCE_DIR}
  --out ${CMAKE_CURRENT_BINARY_DIR}/no-model)
set_tests_properties(sfm_cli_calibrate_without_model PROPERTIES LABELS integration WILL_FAIL ON)
