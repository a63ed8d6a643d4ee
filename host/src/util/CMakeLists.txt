# Subprocesses with an argument vector, bounded reads of files and JSON from outside, the stop
# request of Ctrl-C, outside text made printable, a full disk told apart, base64, progress bars.
find_package(nlohmann_json CONFIG REQUIRED)
add_library(scanhost_util STATIC
  base64.cpp disk_space.cpp json_input.cpp printable.cpp process.cpp progress_bar.cpp stop_signal.cpp
  text_file.cpp)
target_include_directories(scanhost_util PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_util PUBLIC nlohmann_json::nlohmann_json)
