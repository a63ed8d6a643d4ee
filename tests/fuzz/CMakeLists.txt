# libFuzzer targets built with Debian's clang (libFuzzer ships in libclang-rt-14-dev) under ASan
# and UBSan, and a short fuzzing run of each as a test: the protocol's line parser, the network
# camera's reply header, scan.toml, and the scan-folder readers.
find_program(CLANGXX clang++)
if(NOT CLANGXX)
  message(WARNING "clang++ not found: the fuzz targets are skipped (install clang)")
  return()
endif()

set(SCANNER_FUZZ_FLAGS -g -O1 -Wall -Wextra -Werror
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# scanner_fuzz_objects(<var> NAME <name> STD <standard> SOURCES <files...>
#                      [INCLUDES <folders...>] [DEFINES <NAME=value...>])
# Compiles each source with clang and the flags above into <name>.dir/, each with its own depfile
# so that a changed header rebuilds it; <var> gets the object files.
function(scanner_fuzz_objects var)
  cmake_parse_arguments(PARSE_ARGV 1 F "" "NAME;STD" "SOURCES;INCLUDES;DEFINES")
  set(flags -std=${F_STD} ${SCANNER_FUZZ_FLAGS})
  foreach(dir ${F_INCLUDES})
    list(APPEND flags -I${dir})
  endforeach()
  foreach(define ${F_DEFINES})
    list(APPEND flags -D${define})
  endforeach()
  set(objects)
  foreach(source ${F_SOURCES})
    file(RELATIVE_PATH relative ${CMAKE_SOURCE_DIR} ${source})
    set(object ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}.dir/${relative}.o)
    get_filename_component(object_dir ${object} DIRECTORY)
    add_custom_command(OUTPUT ${object}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${object_dir}
      COMMAND ${CLANGXX} ${flags} -MD -MF ${object}.d -c ${source} -o ${object}
      DEPENDS ${source}
      DEPFILE ${object}.d
      COMMENT "libFuzzer build ${F_NAME}: ${relative}"
      VERBATIM)
    list(APPEND objects ${object})
  endforeach()
  set(${var} ${objects} PARENT_SCOPE)
endfunction()

# scanner_fuzz_archive(<var> NAME <name> ...): scanner_fuzz_objects() into lib<name>.a, so that a
# fuzzer links only the members it needs; <var> gets the archive.
function(scanner_fuzz_archive var)
  cmake_parse_arguments(PARSE_ARGV 1 F "" "NAME" "")
  scanner_fuzz_objects(objects NAME ${F_NAME} ${F_UNPARSED_ARGUMENTS})
  set(archive ${CMAKE_CURRENT_BINARY_DIR}/lib${F_NAME}.a)
  add_custom_command(OUTPUT ${archive}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${archive}
    COMMAND ${CMAKE_AR} qcs ${archive} ${objects}
    DEPENDS ${objects}
    COMMENT "libFuzzer build lib${F_NAME}.a"
    VERBATIM)
  set(${var} ${archive} PARENT_SCOPE)
endfunction()

# scanner_fuzzer(<binary> TARGET <target> TEST <test> STD <standard> MAX_LEN <bytes>
#                SECONDS <s> SEEDS <folder> SOURCES <files...> [INCLUDES <folders...>]
#                [DEFINES <NAME=value...>] [ARCHIVES <archives...>] [LIBS <link flags...>]
#                [ENVIRONMENT <VAR=value...>])
# Compiles SOURCES (scanner_fuzz_objects), links <binary> with the archives and libraries, and adds
# <test>: at most SECONDS of fuzzing from the seed corpus SEEDS, new inputs into a scratch corpus in
# the build tree (never the sources), one folder per test so that tests running at once do not
# share one. Label integration.
function(scanner_fuzzer binary)
  cmake_parse_arguments(PARSE_ARGV 1 F "" "TARGET;TEST;STD;MAX_LEN;SECONDS;SEEDS"
                        "SOURCES;INCLUDES;DEFINES;ARCHIVES;LIBS;ENVIRONMENT")
  scanner_fuzz_objects(objects NAME ${binary} STD ${F_STD} SOURCES ${F_SOURCES}
                       INCLUDES ${F_INCLUDES} DEFINES ${F_DEFINES})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${binary})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CLANGXX} ${SCANNER_FUZZ_FLAGS} ${objects} ${F_ARCHIVES} ${F_LIBS} -o ${output}
    DEPENDS ${objects} ${F_ARCHIVES}
    COMMENT "libFuzzer target ${binary}"
    VERBATIM)
  add_custom_target(${F_TARGET} ALL DEPENDS ${output})

  set(run_dir ${CMAKE_CURRENT_BINARY_DIR}/${binary}.run)  # scratch corpus and any crash-* files
  file(MAKE_DIRECTORY ${run_dir})
  add_test(NAME ${F_TEST}
    COMMAND sh -c "rm -rf corpus && mkdir corpus && exec \"$0\" -runs=2000000 -max_total_time=${F_SECONDS} -max_len=${F_MAX_LEN} -timeout=5 corpus \"$1\""
            ${output} ${F_SEEDS}
    WORKING_DIRECTORY ${run_dir})
  set_tests_properties(${F_TEST} PROPERTIES TIMEOUT 300 LABELS integration)
  if(F_ENVIRONMENT)
    set_tests_properties(${F_TEST} PROPERTIES ENVIRONMENT "${F_ENVIRONMENT}")
  endif()
endfunction()

set(host_src ${CMAKE_SOURCE_DIR}/host/src)
set(protocol_src ${CMAKE_SOURCE_DIR}/protocol/src)

# The protocol's line parser, C++14 like everything in protocol/.
file(GLOB protocol_sources CONFIGURE_DEPENDS ${protocol_src}/protocol/*.cpp)
scanner_fuzzer(line_reader_fuzzer TARGET line_reader_fuzz TEST protocol_fuzz_smoke
  STD c++14 MAX_LEN 300 SECONDS 30 SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/line_reader_fuzz.cpp ${protocol_sources}
  INCLUDES ${protocol_src})

# host/src/util and host/src/scanfolder once for the host fuzzers (nlohmann/json is header-only;
# geometry/pose.h, which ground_truth_files.cpp includes, needs Eigen's headers).
file(GLOB util_sources CONFIGURE_DEPENDS ${host_src}/util/*.cpp)
scanner_fuzz_archive(util_archive NAME fuzz_util STD c++17 SOURCES ${util_sources}
  INCLUDES ${host_src} ${protocol_src})
file(GLOB scanfolder_sources CONFIGURE_DEPENDS ${host_src}/scanfolder/*.cpp)
scanner_fuzz_archive(scanfolder_archive NAME fuzz_scanfolder STD c++17
  SOURCES ${scanfolder_sources} INCLUDES ${host_src} ${protocol_src} /usr/include/eigen3)

# The network camera's reply header line (protocol/CAMERA.md).
scanner_fuzzer(camera_reply_fuzzer TARGET camera_reply_fuzz TEST camera_reply_fuzzer_smoke
  STD c++17 MAX_LEN 4096 SECONDS 25 SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/camera_reply_seeds
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/camera_reply_fuzz.cpp ${host_src}/camera/camera_reply.cpp
  INCLUDES ${host_src} ${protocol_src}
  ARCHIVES ${util_archive})

# scan.toml, against Debian's libtomlplusplus.so as scanhost uses it (the defines its CMake
# package sets), so the parser itself is not instrumented. Compiled header-only, toml++ 3.3.0 fails
# within seconds on its own bugs: the assertion in parse_key() on a table header such as "[\x04]"
# or "[[[1]]]" (marzer/tomlplusplus#301), and UBSan's "unreachable" in
# is_non_ascii_horizontal_whitespace() on a character such as U+0380 (marzer/tomlplusplus#295);
# the release library answers both with a parse_error.
scanner_fuzzer(scan_config_fuzzer TARGET scan_config_fuzz TEST scan_config_fuzzer_smoke
  STD c++17 MAX_LEN 2048 SECONDS 25 SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/scan_config_seeds
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scan_config_fuzz.cpp ${host_src}/config/scan_config.cpp
  INCLUDES ${host_src}
  DEFINES TOML_HEADER_ONLY=0 TOML_SHARED_LIB=1
  ARCHIVES ${util_archive}
  LIBS -ltomlplusplus)

# The scan-folder readers on a folder the input describes (see scan_folder_fuzz.cpp); SHA-256 from
# OpenSSL. Each run writes and removes a folder (and a resume fsyncs): on tmpfs it runs about seven
# times as fast as on a disk, and spares the disk.
set(scan_folder_env)
if(IS_DIRECTORY /dev/shm)
  set(scan_folder_env TMPDIR=/dev/shm)
endif()
scanner_fuzzer(scan_folder_fuzzer TARGET scan_folder_fuzz TEST scan_folder_fuzzer_smoke
  STD c++17 MAX_LEN 4096 SECONDS 25 SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/scan_folder_seeds
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scan_folder_fuzz.cpp
  INCLUDES ${host_src} ${protocol_src}
  ARCHIVES ${scanfolder_archive} ${util_archive}
  LIBS -lcrypto
  ENVIRONMENT ${scan_folder_env})
