# Dense reconstruction and cloud cleanup: DBSCAN, SOR, PLY, COLMAP depth maps, PatchMatch MVS,
# stereo_fusion, the templeSparseRing and simulator scans; and bench-dense.
add_executable(dense_cloud_tests cloud_test.cpp ply_test.cpp)
target_link_libraries(dense_cloud_tests PRIVATE scanhost_cloud GTest::gtest_main)
gtest_discover_tests(dense_cloud_tests)
