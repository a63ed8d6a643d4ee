# Reconstruction, sparse part: scan folder reader, COLMAP-driven structure from motion, metrics.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(fmt CONFIG REQUIRED)

add_library(scanhost_scan STATIC ../scan/scan_folder.cpp ../scan/angle_list.cpp)
target_include_directories(scanhost_scan PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_scan PUBLIC nlohmann_json::nlohmann_json scanhost_util)

add_library(scanhost_sfm STATIC
  alignment.cpp colmap_database.cpp colmap_model.cpp
  colmap_runner.cpp ground_truth.cpp masks.cpp pairs.cpp
  pipeline.cpp ring_fit.cpp turntable_calibration.cpp)
target_include_directories(scanhost_sfm PUBLIC ${SCANHOST_SRC} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(scanhost_sfm PUBLIC scanhost_scan scanhost_util Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE SQLite::SQLite3 fmt::fmt)

# The figures a photogrammetrist reports: the sparse stage's, and the dense cloud's against a
# simulated scan's ground-truth mesh.
add_library(scanhost_report STATIC ../report/metrics.cpp ../report/mesh_distance.cpp
  ../report/cloud_accuracy.cpp ../report/ground_truth_cloud.cpp)
target_include_directories(scanhost_report PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_report PUBLIC scanhost_sfm scanhost_cloud
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

find_package(CLI11 CONFIG REQUIRED)
add_library(scanhost_sfm_commands STATIC commands.cpp command_line.cpp)
target_link_libraries(scanhost_sfm_commands PUBLIC scanhost_sfm scanhost_report scanhost_mvs CLI11::CLI11
  PRIVATE fmt::fmt)
target_link_libraries(scanhost PRIVATE scanhost_sfm_commands)

target_compile_definitions(scanhost_sfm_commands PRIVATE SCANNER_DEFAULT_PROFILE="${MACHINE_PROFILE}")
