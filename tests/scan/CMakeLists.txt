# `scanhost scan` and `scanhost board`: config, shot checks, scan folder writer, turntable
# recovery and the scan loop against in-process fakes; command-line errors of the real binary.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(scan_fakes STATIC fake_turntable.cpp)
target_link_libraries(scan_fakes PUBLIC scanhost_capture PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(scan_tests
  config_test.cpp shot_check_test.cpp scan_writer_test.cpp scan_folder_hostile_test.cpp
  turntable_test.cpp scan_loop_test.cpp scan_command_test.cpp)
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

# The binary as a user meets it: each bad input exits with its documented status
# (docs/exit-status.md) and a message naming what is wrong.
set(scan_tmp ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${scan_tmp})
file(WRITE ${scan_tmp}/bad.toml "images = 80\n[shots]\nreshoot = 2\n")
file(WRITE ${scan_tmp}/wrapping.toml "images = 4294967304\n")
file(WRITE ${scan_tmp}/a-file "not a folder")
file(WRITE ${scan_tmp}/pickup/0000.jpg "a folder camera opens on this (the port fails first)")
function(cli_test name status expect)
  string(JOIN " " arguments ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:scanhost> ${arguments}"
    "-DSTATUS=${status}" "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(${name} PROPERTIES LABELS integration)
endfunction()
# 2: the command line or the configuration is wrong; nothing was done.
cli_test(cli_unknown_flag 2 "The following argument was not expected: --no-such-flag" scan --no-such-flag)
cli_test(cli_unknown_command 2 "A subcommand is required" fly)
cli_test(cli_no_command 2 "A subcommand is required" "")
cli_test(scan_cli_bad_flag 2 "Could not convert: --images = many" scan --images many)
cli_test(cli_int_overflow 2 "--images" scan --images 4294967304)
cli_test(cli_nan 2 "must be a finite number .is nan" scan --sim --sim-unplug-for nan)
cli_test(cli_inf 2 "must be a finite number .is inf" scan --start-deg inf)
cli_test(scan_cli_bad_config 2 "shots.reshoot is not a known key" scan --config ${scan_tmp}/bad.toml)
cli_test(scan_cli_config_wraps 2 "images is out of range .is 4294967304" scan --config ${scan_tmp}/wrapping.toml)
cli_test(scan_cli_bad_value 2 "images must be in 1..3600" scan --images 0 --no-reconstruct)
cli_test(scan_cli_bad_direction 2 "--direction must be .ccw. or .cw." scan --direction up)
cli_test(board_cli_bad_action 2 "usage: scanhost board" board fly)
cli_test(report_cli_bad_size 2 "--shot-size: Value 1 not in range 32 to 4096" report ${scan_tmp} --shot-size 1)
cli_test(export_cli_bad_format 2 "--format: png not in {stl,glb,obj,ply}" export ${scan_tmp} --format png --out x.png)
cli_test(sim_cli_open_bind 2 "without a token would let anyone on that network" sim --camera-bind 0.0.0.0 --duration 1)
# 0: help and version.
cli_test(cli_help 0 "Usage:" scan --help)
# A token from the environment lets the simulator's camera listen beyond loopback.
add_test(NAME sim_cli_open_bind_with_a_token
  COMMAND ${CMAKE_COMMAND} -E env SCANHOST_CAMERA_TOKEN=s3cret $<TARGET_FILE:scanhost> sim
          --camera-bind 0.0.0.0 --camera-port 0 --speed 4 --duration 0.5)
set_tests_properties(sim_cli_open_bind_with_a_token PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "camera 0.0.0.0:[0-9]+")
# 1: it ran and failed; the message says why and what to do.
cli_test(scan_cli_absent_port 1 "scanhost-no-such-port does not exist" scan --port /dev/scanhost-no-such-port
  --camera folder --camera-folder ${scan_tmp}/pickup --no-reconstruct)
cli_test(export_cli_no_mesh 1 "holds no mesh.ply .nor reconstruction/mesh.ply.: run scanhost reconstruct first" export ${scan_tmp} --format stl --out ${scan_tmp}/x.stl)
cli_test(report_cli_no_reconstruction 1 "pickup-ws holds no reconstruction: run scanhost reconstruct first" report
  ${scan_tmp}/pickup --out ${scan_tmp}/pickup-ws)
cli_test(scan_cli_not_a_serial_port 1 "/dev/null is not a serial port" scan --port /dev/null
  --camera folder --camera-folder ${scan_tmp}/pickup --no-reconstruct)
cli_test(scan_cli_out_is_a_file 1 "is a file, not a folder: give another --out[\r\n]*$" scan --sim --out ${scan_tmp}/a-file
  --no-reconstruct)
cli_test(scan_cli_out_not_a_scan 1 "already exists and is not empty: give another --out[\r\n]*$" scan --sim
  --out ${scan_tmp} --no-reconstruct)
cli_test(scan_cli_camera_cannot_open 1 "no-such-video" scan --camera opencv
  --camera-source ${scan_tmp}/no-such-video.mp4 --no-reconstruct)
cli_test(scan_cli_resume_not_a_scan 1 "not a scan folder" scan --resume ${scan_tmp})
cli_test(board_cli_absent_port 1 "scanhost-no-such-port" board --port /dev/scanhost-no-such-port info)
cli_test(board_cli_not_a_serial_port 1 "/dev/null is not a serial port" board --port /dev/null status)
cli_test(reconstruct_cli_colmap_not_a_program 2 "'/etc/passwd' is not an executable program"
  reconstruct ${scan_tmp}/pickup --out ${scan_tmp}/recon --colmap /etc/passwd)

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

# Ctrl-C, SIGTERM and a full disk (a tmpfs; skipped where it cannot be mounted) against the real
# binary's reconstruction of a small simulated scan, made once.
set(hostile_script ${CMAKE_CURRENT_SOURCE_DIR}/reconstruct_hostile_test.sh)
set(hostile_work ${CMAKE_CURRENT_BINARY_DIR}/reconstruct_hostile)
foreach(case scan signals foreign-out full-disk)
  add_test(NAME reconstruct_hostile_${case}
    COMMAND bash ${hostile_script} $<TARGET_FILE:scanhost> ${hostile_work} ${case})
  set_tests_properties(reconstruct_hostile_${case} PROPERTIES LABELS integration TIMEOUT 600
    SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(reconstruct_hostile_scan PROPERTIES FIXTURES_SETUP hostile_scan)
set_tests_properties(reconstruct_hostile_signals reconstruct_hostile_foreign-out
  reconstruct_hostile_full-disk PROPERTIES
  FIXTURES_REQUIRED hostile_scan RESOURCE_LOCK hostile_scan)
