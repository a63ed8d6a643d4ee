# Dense reconstruction and cloud cleanup: DBSCAN, SOR, PLY, COLMAP depth maps, PatchMatch MVS,
# stereo_fusion, the templeSparseRing and simulator scans; and bench-dense.
add_executable(dense_cloud_tests cloud_test.cpp ply_test.cpp platter_test.cpp)
target_link_libraries(dense_cloud_tests PRIVATE scanhost_cloud GTest::gtest_main)
scanner_gtest(dense_cloud_tests unit)

# The cloud against a ground-truth mesh (evaluation/cloud_accuracy.h, ground_truth_accuracy.h).
add_executable(dense_accuracy_tests cloud_accuracy_test.cpp)
target_link_libraries(dense_accuracy_tests PRIVATE scanhost_pipeline GTest::gtest_main)
scanner_gtest(dense_accuracy_tests unit)

add_library(dense_synthetic STATIC synthetic_scene.cpp)
target_link_libraries(dense_synthetic PUBLIC scanhost_mvs)
add_executable(dense_mvs_tests patch_match_test.cpp platter_region_test.cpp)
target_link_libraries(dense_mvs_tests PRIVATE dense_synthetic GTest::gtest_main)
# Two of them fuse with COLMAP's stereo_fusion.
scanner_gtest(dense_mvs_tests unit
  INTEGRATION StereoFusion.FusesTrueDepthMapsToPointsOnTheSurface
              RunMvs.WritesMapsThatFuseOntoTheSphere)

add_executable(dense_pipeline_tests dense_pipeline_test.cpp)
target_link_libraries(dense_pipeline_tests PRIVATE scanhost_pipeline GTest::gtest_main)
# The whole dense stage on templeSparseRing; the CUDA wrapper stops at patch_match_stereo, and
# the bad inputs run `false` as their colmap.
scanner_gtest(dense_pipeline_tests e2e
  INTEGRATION DenseStage.ColmapWithCudaRunsItsOwnPatchMatchStereo
              DenseStage.BadInputsGiveClearErrors
              DenseStage.DenseSizeZeroAsksTheUndistorterForNoLimit
  PROPERTIES TIMEOUT 600)

# The issue's F-score test on the simulator's bunny; needs the simulator's renderer.
if(TARGET scanhost_sim_camera)
  add_executable(dense_bunny_tests bunny_scan_test.cpp platter_cut_test.cpp platter_cut_ci.cpp
    mesh_truth.cpp mesh_shapes_test.cpp ../sfm/sim_scan_writer.cpp)
  target_include_directories(dense_bunny_tests PRIVATE ../sfm)
  target_link_libraries(dense_bunny_tests PRIVATE scanhost_pipeline scanhost_sim_camera
    report_browser GTest::gtest_main)
  scanner_gtest(dense_bunny_tests e2e PROPERTIES TIMEOUT 600)

  # The platter cut's whole matrix (platter_matrix.cpp): hours, so not a CTest test. Not in `all`.
  add_executable(platter_matrix_tests EXCLUDE_FROM_ALL platter_cut_test.cpp platter_matrix.cpp
    ../sfm/sim_scan_writer.cpp)
  target_include_directories(platter_matrix_tests PRIVATE ../sfm)
  target_link_libraries(platter_matrix_tests PRIVATE scanhost_pipeline scanhost_sim_camera
    GTest::gtest_main)
  add_custom_target(check-platter-matrix COMMAND platter_matrix_tests DEPENDS platter_matrix_tests
    USES_TERMINAL COMMENT "check-platter-matrix: the platter cut on every scan of its issue")
else()
  add_test(NAME dense_bunny_skipped COMMAND ${CMAKE_COMMAND} -E echo
    "SKIP: the simulator's renderer (library scanhost_sim_camera) is not in this build")
  set_tests_properties(dense_bunny_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:" LABELS e2e)
endif()

# bench-dense: build it in a Release tree (cmake -DCMAKE_BUILD_TYPE=Release) for figures that
# mean anything. Not part of `all`.
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search segmentation filters)
add_executable(bench_dense EXCLUDE_FROM_ALL bench_dense.cpp)
target_include_directories(bench_dense SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_dense PRIVATE dense_synthetic ${PCL_LIBRARIES})
if(TARGET scanhost_sim_camera)
  # The whole dense stage on an 80-view bunny scan rendered at 1280x960 (about 20 min here).
  add_executable(bench_dense_stage EXCLUDE_FROM_ALL bench_dense_stage.cpp ../sfm/sim_scan_writer.cpp)
  target_include_directories(bench_dense_stage PRIVATE ../sfm)
  target_link_libraries(bench_dense_stage PRIVATE scanhost_pipeline scanhost_sim_camera)
  # The platter's region left out of the PatchMatch against every pixel matched (a few minutes).
  add_executable(bench_platter_region EXCLUDE_FROM_ALL bench_platter_region.cpp
    ../sfm/sim_scan_writer.cpp)
  target_include_directories(bench_platter_region PRIVATE ../sfm)
  target_link_libraries(bench_platter_region PRIVATE scanhost_pipeline scanhost_sim_camera)
  add_custom_target(bench-dense COMMAND bench_dense COMMAND bench_dense_stage
    COMMAND bench_platter_region
    DEPENDS bench_dense bench_dense_stage bench_platter_region USES_TERMINAL
    COMMENT "bench-dense: CPU MVS per view; DBSCAN and SOR against PCL on 1M points; the dense stage of an 80-view scan; the platter's region")
else()
  add_custom_target(bench-dense COMMAND bench_dense DEPENDS bench_dense USES_TERMINAL
    COMMENT "bench-dense: CPU MVS per view; DBSCAN and SOR against PCL on 1M points")
endif()
