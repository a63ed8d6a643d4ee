# Sparse reconstruction: masks, turntable pairs, tracks, COLMAP-driven structure from motion, the
# turntable calibration and its bundle adjustment (Ceres), reference poses.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(fmt CONFIG REQUIRED)
find_package(Ceres CONFIG REQUIRED)
add_library(scanhost_sfm STATIC
  masks.cpp pairs.cpp reference_poses.cpp sparse_reconstruction.cpp tracks.cpp
  turntable_adjustment.cpp turntable_calibration.cpp turntable_poses.cpp)
target_include_directories(scanhost_sfm PUBLIC ${SCANHOST_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanhost_sfm PUBLIC scanhost_colmap scanhost_geometry scanhost_scanfolder
  ${OpenCV_LIBS} PRIVATE fmt::fmt Ceres::ceres)
