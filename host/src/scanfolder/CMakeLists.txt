# The scan folder: the one reader and writer of scan.json, journal.jsonl and groundtruth/.
find_package(nlohmann_json CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
add_library(scanhost_scanfolder STATIC
  records.cpp image_file.cpp scan_input.cpp scan_writer.cpp angle_list.cpp ground_truth_files.cpp)
target_include_directories(scanhost_scanfolder PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_scanfolder PUBLIC nlohmann_json::nlohmann_json scanhost_util
  scanhost_geometry PRIVATE OpenSSL::Crypto)
