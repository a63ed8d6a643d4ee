# scanhost as a user meets it: version, help, selfcheck (bad flags: tests/scan/CMakeLists.txt).
add_test(NAME scanhost_version COMMAND scanhost --version)
set_tests_properties(scanhost_version PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "^scanhost ${PROJECT_VERSION}")

add_test(NAME scanhost_help COMMAND scanhost --help)
set_tests_properties(scanhost_help PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "selfcheck.*scan.*reconstruct")

add_test(NAME scanhost_selfcheck COMMAND scanhost selfcheck)
set_tests_properties(scanhost_selfcheck PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "ok +colmap +COLMAP 3")

add_executable(host_tests profile_test.cpp serial_port_test.cpp board_client_test.cpp camera_backends_test.cpp
  util_test.cpp)
target_link_libraries(host_tests PRIVATE scanhost_profile scanhost_board scanhost_camera GTest::gtest_main)
target_compile_definitions(host_tests PRIVATE MACHINE_PROFILE_PATH="${MACHINE_PROFILE}")
scanner_gtest(host_tests unit)

add_test(NAME scanhost_ports COMMAND scanhost ports)
set_tests_properties(scanhost_ports PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "PORT +USB ID|no serial ports found")
