# Sparse reconstruction: masks, turntable pairs, COLMAP-driven structure from motion, the
# turntable calibration, reference poses.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(fmt CONFIG REQUIRED)
add_library(scanhost_sfm STATIC
  masks.cpp pairs.cpp reference_poses.cpp sparse_reconstruction.cpp turntable_calibration.cpp)
target_include_directories(scanhost_sfm PUBLIC ${SCANHOST_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanhost_sfm PUBLIC scanhost_colmap scanhost_geometry scanhost_scanfolder
  ${OpenCV_LIBS} PRIVATE fmt::fmt)
