# Subprocesses with an argument vector, whole-file reads.
add_library(scanhost_util STATIC process.cpp text_file.cpp)
target_include_directories(scanhost_util PUBLIC ${SCANHOST_SRC})
