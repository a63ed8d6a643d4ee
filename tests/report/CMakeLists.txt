# The scan report (host/src/report): its parts without a browser, the terminal's progress lines,
# and the page in headless Chromium (browser_check, shared with the sfm and dense tests whose
# reconstructions end in a report).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(report_tests report_test.cpp terminal_test.cpp)
target_link_libraries(report_tests PRIVATE scanhost_report scanhost_pipeline opencv_core
  opencv_imgcodecs GTest::gtest_main)
scanner_gtest(report_tests unit)

add_library(report_browser STATIC browser_check.cpp)
target_include_directories(report_browser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(report_browser PUBLIC scanhost_util nlohmann_json::nlohmann_json opencv_core
  GTest::gtest PRIVATE opencv_imgproc opencv_imgcodecs)

add_executable(report_browser_tests report_browser_test.cpp)
target_link_libraries(report_browser_tests PRIVATE report_browser scanhost_pipeline
  opencv_core opencv_imgcodecs GTest::gtest_main)
scanner_gtest(report_browser_tests integration PROPERTIES TIMEOUT 300)

# bench-report: the 80-shot report's size and time (bench_report.cpp; the scan first, minutes).
# Build it in a Release tree for figures that mean anything. Not part of `all`.
add_executable(bench_report EXCLUDE_FROM_ALL bench_report.cpp)
target_link_libraries(bench_report PRIVATE scanhost_report)
add_custom_target(bench-report COMMAND bench_report $<TARGET_FILE:scanhost> DEPENDS bench_report
  scanhost USES_TERMINAL COMMENT "bench-report: the size and time of an 80-shot scan's report")
