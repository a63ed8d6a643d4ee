# The scan's settings file (scan.toml).
find_package(tomlplusplus CONFIG REQUIRED)
add_library(scanhost_config STATIC scan_config.cpp)
target_include_directories(scanhost_config PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_config PUBLIC scanhost_util PRIVATE tomlplusplus::tomlplusplus)
