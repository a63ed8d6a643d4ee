# Meshes: the screened Poisson surface (PCL), trimmed where unsupported or outside the visual
# hull, the flat bottom at the platter's top, colours from the best views (or the cloud) or a
# texture atlas, a lighter copy for the web (meshoptimizer), the topology checks, and the files
# (assimp: STL, GLB, OBJ, PLY).
find_package(PCL 1.12 REQUIRED COMPONENTS common surface)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(TBB CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
add_library(scanhost_mesh STATIC
  topology.cpp poisson.cpp flat_bottom.cpp trim.cpp visual_hull.cpp depth_buffer.cpp
  vertex_colors.cpp view_colors.cpp texture_atlas.cpp simplify.cpp mesh_export.cpp)
target_include_directories(scanhost_mesh PUBLIC ${SCANHOST_SRC})
target_include_directories(scanhost_mesh SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
# visual_hull.h and view_colors.h hand masks and images over as cv::Mat.
target_link_libraries(scanhost_mesh PUBLIC scanhost_cloud opencv_core
  PRIVATE ${PCL_LIBRARIES} opencv_imgproc opencv_imgcodecs TBB::tbb assimp::assimp
          meshoptimizer::meshoptimizer)
