# The orchestration above the stages: the reconstruction (stages, workspace, metrics.json written
# once, the report), the scan (capture into a scan folder, then the reconstruction) and the report
# on its own.
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(spdlog CONFIG REQUIRED)
add_library(scanhost_pipeline STATIC
  dense_stage.cpp export.cpp mesh_stage.cpp metrics_json.cpp progress_lines.cpp reconstruction.cpp
  report_stage.cpp
  scan_session.cpp workspace.cpp)
target_include_directories(scanhost_pipeline PUBLIC ${SCANHOST_SRC})
target_compile_definitions(scanhost_pipeline PRIVATE SCANNER_DEFAULT_PROFILE="${MACHINE_PROFILE}")
target_link_libraries(scanhost_pipeline PUBLIC scanhost_sfm scanhost_mvs scanhost_mesh scanhost_cloud scanhost_profile
  scanhost_evaluation scanhost_report scanhost_scanfolder scanhost_capture scanhost_sim PRIVATE fmt::fmt nlohmann_json::nlohmann_json spdlog::spdlog
  opencv_core opencv_imgcodecs)
