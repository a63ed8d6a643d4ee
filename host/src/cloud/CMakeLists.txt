# Point clouds: PLY files, neighbour search, DBSCAN, statistical and radius outlier removal, the
# platter's removal, and the cleanup chain.
find_package(Eigen3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
add_library(scanhost_cloud STATIC
  ply.cpp point_cloud.cpp grid.cpp neighbors.cpp dbscan.cpp outliers.cpp voxel.cpp clean.cpp
  platter_removal.cpp)
target_include_directories(scanhost_cloud PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_cloud PUBLIC Eigen3::Eigen TBB::tbb)
