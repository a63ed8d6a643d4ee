# The figures a photogrammetrist reports: the sparse model's, and the dense cloud's against a
# simulated scan's ground-truth mesh.
find_package(fmt CONFIG REQUIRED)
add_library(scanhost_evaluation STATIC
  sparse_metrics.cpp mesh_distance.cpp cloud_accuracy.cpp ground_truth_accuracy.cpp)
target_include_directories(scanhost_evaluation PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_evaluation PUBLIC scanhost_sfm scanhost_cloud scanhost_geometry
  scanhost_scanfolder PRIVATE fmt::fmt)
