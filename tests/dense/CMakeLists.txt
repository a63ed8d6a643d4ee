# Dense reconstruction and cloud cleanup: DBSCAN, SOR, PLY, COLMAP depth maps, PatchMatch MVS,
# stereo_fusion, the templeSparseRing and simulator scans; and bench-dense.
add_executable(dense_cloud_tests cloud_test.cpp ply_test.cpp)
target_link_libraries(dense_cloud_tests PRIVATE scanhost_cloud GTest::gtest_main)
gtest_discover_tests(dense_cloud_tests)

add_library(dense_synthetic STATIC synthetic_scene.cpp)
target_link_libraries(dense_synthetic PUBLIC scanhost_mvs)
add_executable(dense_mvs_tests patch_match_test.cpp)
target_link_libraries(dense_mvs_tests PRIVATE dense_synthetic GTest::gtest_main)
gtest_discover_tests(dense_mvs_tests)
