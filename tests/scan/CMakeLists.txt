# `scanhost scan` and `scanhost board`: config, shot checks, scan folder writer, turntable
# recovery and the scan loop against in-process fakes; command-line errors of the real binary.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(scan_fakes STATIC fake_turntable.cpp)
target_link_libraries(scan_fakes PUBLIC scanhost_capture PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(scan_tests
  config_test.cpp shot_check_test.cpp scan_writer_test.cpp turntable_test.cpp scan_loop_test.cpp
  scan_command_test.cpp)
target_link_libraries(scan_tests PRIVATE scan_fakes scanhost_app scanhost_scanfolder
  opencv_core opencv_imgcodecs GTest::gtest_main)
# The continuous-mode scans spin the fake platter in real time, a 2 s turn each.
scanner_gtest(scan_tests unit INTEGRATION ScanLoop.ContinuousMode* PROPERTIES TIMEOUT 120)

# scan --sim: the built-in simulator through the real pty and network camera code, in process
# (with its faults) and as the real binary (Ctrl-C, then --resume).
add_library(scan_sim_checks STATIC sim_scan_checks.cpp)
target_link_libraries(scan_sim_checks PUBLIC scanhost_capture scanhost_sim_camera GTest::gtest)
add_executable(scan_sim_tests sim_scan_test.cpp)
target_link_libraries(scan_sim_tests PRIVATE scan_sim_checks scanhost_app GTest::gtest_main)
if(SCANNER_HAVE_SIMAVR AND SCANNER_HAVE_FIRMWARE)
  target_compile_definitions(scan_sim_tests PRIVATE SCANNER_FIRMWARE_ELF="${FIRMWARE_ELF}")
  add_dependencies(scan_sim_tests firmware-avr)
endif()
# The 80-image scans (about 40 s each) are e2e; the 6-image one is not.
scanner_gtest(scan_sim_tests integration E2E SimScan.EightyShots* PROPERTIES TIMEOUT 300)
add_executable(scan_sim_resume_tests sim_resume_test.cpp)
target_link_libraries(scan_sim_resume_tests PRIVATE scan_sim_checks GTest::gtest_main)
target_compile_definitions(scan_sim_resume_tests PRIVATE SCANHOST_BINARY="$<TARGET_FILE:scanhost>")
add_dependencies(scan_sim_resume_tests scanhost)
scanner_gtest(scan_sim_resume_tests integration PROPERTIES TIMEOUT 300)

# The binary: bad flags, a bad config, an absent port, a camera that cannot open. Each must exit
# non-zero with a message naming what is wrong.
set(scan_tmp ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${scan_tmp})
file(WRITE ${scan_tmp}/bad.toml "images = 80\n[shots]\nreshoot = 2\n")
file(WRITE ${scan_tmp}/pickup/0000.jpg "a folder camera opens on this (the port fails first)")
function(scan_cli_test name expect)
  string(JOIN " " arguments ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:scanhost> ${arguments}"
    "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(${name} PROPERTIES LABELS integration)
endfunction()
scan_cli_test(scan_cli_bad_flag "Could not convert: --images = many" scan --images many)
scan_cli_test(scan_cli_bad_config "shots.reshoot is not a known key" scan --config ${scan_tmp}/bad.toml)
scan_cli_test(scan_cli_bad_value "images must be in 1..3600" scan --images 0 --no-reconstruct)
scan_cli_test(scan_cli_bad_direction "--direction must be .ccw. or .cw." scan --direction up)
scan_cli_test(scan_cli_absent_port "scanhost-no-such-port" scan --port /dev/scanhost-no-such-port
  --camera folder --camera-folder ${scan_tmp}/pickup --no-reconstruct)
scan_cli_test(scan_cli_camera_cannot_open "no-such-video" scan --camera opencv
  --camera-source ${scan_tmp}/no-such-video.mp4 --no-reconstruct)
scan_cli_test(scan_cli_resume_not_a_scan "not a scan folder" scan --resume ${scan_tmp})
scan_cli_test(board_cli_bad_action "usage: scanhost board" board fly)
scan_cli_test(board_cli_absent_port "scanhost-no-such-port" board --port /dev/scanhost-no-such-port info)

# bench-capture: a full scan's timing against the sum of its parts (see bench_capture.cpp).
add_executable(bench_capture bench_capture.cpp)
target_link_libraries(bench_capture PRIVATE scan_fakes scanhost_profile opencv_core opencv_imgproc
  opencv_imgcodecs)
target_compile_definitions(bench_capture PRIVATE MACHINE_PROFILE_PATH="${MACHINE_PROFILE}")
add_custom_target(bench-capture COMMAND bench_capture ${MACHINE_PROFILE} 80 DEPENDS bench_capture
  USES_TERMINAL COMMENT "80-image capture against the fakes at the default machine profile")

# The same scan against the real turntable.elf in simavr (needs the harness and the cross build).
if(SCANNER_HAVE_SIMAVR AND SCANNER_HAVE_FIRMWARE)
  add_executable(scan_simavr_tests simavr_scan_test.cpp)
  target_link_libraries(scan_simavr_tests PRIVATE scan_fakes turntable_simavr GTest::gtest_main)
  target_compile_definitions(scan_simavr_tests PRIVATE SCANNER_FIRMWARE_ELF="${FIRMWARE_ELF}")
  add_dependencies(scan_simavr_tests firmware-avr)
  scanner_gtest(scan_simavr_tests e2e PROPERTIES TIMEOUT 180)
else()
  add_test(NAME scan_simavr_skipped COMMAND ${CMAKE_COMMAND} -E echo
    "SKIP: the simavr scan needs libsimavr and the AVR cross build (turntable.elf)")
  set_tests_properties(scan_simavr_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:" LABELS e2e)
endif()
