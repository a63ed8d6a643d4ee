# Dense stereo: the CPU PatchMatch MVS writing COLMAP-format depth and normal maps, and the
# stereo stage around it (image_undistorter, MVS or COLMAP's CUDA patch_match_stereo,
# stereo_fusion).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(TBB CONFIG REQUIRED)
add_library(scanhost_mvs STATIC
  depth_map_io.cpp view.cpp view_selection.cpp photo_consistency.cpp patch_match.cpp
  consistency.cpp tie_points.cpp platter_region.cpp mvs.cpp dense_stereo.cpp)
target_include_directories(scanhost_mvs PUBLIC ${SCANHOST_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanhost_mvs PUBLIC scanhost_cloud scanhost_colmap scanhost_util opencv_core
  opencv_imgproc opencv_imgcodecs TBB::tbb)
