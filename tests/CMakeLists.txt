# Unit, integration and end-to-end tests, all registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the tests find data: the repository's own (the bunny) and ../shared's (the Middlebury
# rings; tests that need them skip, naming what is missing).
add_compile_definitions(SCANNER_DATA_DIR="${SCANNER_DATA_DIR}"
                        SCANNER_PROJECT_DATA_DIR="${SCANNER_PROJECT_DATA_DIR}")

# Every test carries exactly one of these labels (labels.every_test_has_one checks it):
#   unit         in process and quick: no external program (COLMAP, simavr, OpenSCAD, admesh, the
#                AVR binutils, not even /bin/false as a stand-in), no scanhost binary, no pty or
#                TCP between processes, no wait on the wall clock longer than a fraction of a
#                second. `scripts/test.sh --quick` runs these only (`ctest -L '^unit$'`).
#                format.clang_format and labels.every_test_has_one (clang-format and ctest
#                reading the tree) are unit all the same.
#   integration  an external program, real processes or the wall clock: COLMAP on small inputs,
#                the firmware in simavr, OpenSCAD renders, the command lines of the binaries, the
#                simulator over its pty, the fuzzer's bounded run.
#   e2e          the product's long runs: an 80-image scan, or the reconstruction of a whole data
#                set or rendered scan (sparse and/or dense stage); tens of seconds to minutes each.
# GoogleTest executables register with scanner_gtest() below; a test added with add_test gets its
# label with set_tests_properties(<name> PROPERTIES LABELS <label>).
set(SCANNER_TEST_LABELS unit integration e2e)
# CTest starts the costliest tests first (on a fresh clone it has no timings of its own): the
# minutes-long e2e runs begin at once, beside the rest, instead of last, alone on one core.
set(SCANNER_TEST_COST_unit 0)
set(SCANNER_TEST_COST_integration 10)
set(SCANNER_TEST_COST_e2e 1000)

# scanner_gtest(<target> <label> [UNIT|INTEGRATION|E2E <gtest pattern>...]...
#               [PROPERTIES <name> <value>...] [other gtest_discover_tests arguments])
# The tests of <target> get <label>, except those that match a pattern given after another
# label's keyword (gtest filter patterns: Suite.Name or Suite.*), which get that label instead.
# labels.every_test_has_one also fails when such a pattern no longer matches any test.
function(scanner_gtest target label)
  # gtest_discover_tests' own keywords are parsed too, so that they end a list of patterns.
  set(flags NO_PRETTY_TYPES NO_PRETTY_VALUES)
  set(values TEST_PREFIX TEST_SUFFIX WORKING_DIRECTORY TEST_LIST DISCOVERY_TIMEOUT XML_OUTPUT_DIR
             DISCOVERY_MODE)
  cmake_parse_arguments(PARSE_ARGV 2 arg "${flags}" "${values}"
                        "UNIT;INTEGRATION;E2E;PROPERTIES;EXTRA_ARGS;TEST_FILTER")
  if(NOT label IN_LIST SCANNER_TEST_LABELS)
    message(FATAL_ERROR "scanner_gtest(${target}): '${label}' is not one of ${SCANNER_TEST_LABELS}")
  endif()
  if(arg_UNPARSED_ARGUMENTS OR DEFINED arg_TEST_FILTER)
    message(FATAL_ERROR "scanner_gtest(${target}): unexpected ${arg_UNPARSED_ARGUMENTS} "
      "${arg_TEST_FILTER} (name the exceptions after UNIT, INTEGRATION or E2E, not in a TEST_FILTER)")
  endif()
  # Listing the tests runs the executable at build time; on a loaded 2-core machine an ASan
  # binary can take longer than gtest_discover_tests' 5 s default to start.
  if(NOT DEFINED arg_DISCOVERY_TIMEOUT)
    set(arg_DISCOVERY_TIMEOUT 60)
  endif()
  set(common "")
  foreach(flag IN LISTS flags)
    if(arg_${flag})
      list(APPEND common ${flag})
    endif()
  endforeach()
  foreach(value IN LISTS values)
    if(DEFINED arg_${value})
      list(APPEND common ${value} ${arg_${value}})
    endif()
  endforeach()
  if(arg_EXTRA_ARGS)
    list(APPEND common EXTRA_ARGS ${arg_EXTRA_ARGS})
  endif()
  set(excepted "")
  foreach(other IN LISTS SCANNER_TEST_LABELS)
    string(TOUPPER ${other} keyword)
    if(NOT arg_${keyword})
      continue()
    endif()
    if(other STREQUAL label)
      message(FATAL_ERROR "scanner_gtest(${target}): ${keyword} exceptions to label ${label}")
    endif()
    list(JOIN arg_${keyword} ":" filter)
    gtest_discover_tests(${target} ${common} TEST_FILTER ${filter}
      PROPERTIES ${arg_PROPERTIES} LABELS ${other} COST ${SCANNER_TEST_COST_${other}})
    foreach(pattern IN LISTS arg_${keyword})
      set_property(GLOBAL APPEND PROPERTY SCANNER_LABEL_EXCEPTIONS
        "${other} ${arg_TEST_PREFIX}${pattern}${arg_TEST_SUFFIX}")
    endforeach()
    list(APPEND excepted ${arg_${keyword}})
  endforeach()
  set(rest "")
  if(excepted)
    list(JOIN excepted ":" joined)
    set(rest TEST_FILTER -${joined})
  endif()
  gtest_discover_tests(${target} ${common} ${rest}
    PROPERTIES ${arg_PROPERTIES} LABELS ${label} COST ${SCANNER_TEST_COST_${label}})
endfunction()

add_executable(protocol_tests
  protocol/fixed_test.cpp
  protocol/line_test.cpp)
target_link_libraries(protocol_tests PRIVATE scanner_protocol GTest::gtest_main)
scanner_gtest(protocol_tests unit)

# Every other test area (host, fuzz, simavr, sim, scan, sfm, dense, mechanics, ...) keeps its
# own CMakeLists.txt in its folder.
file(GLOB area_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${area_lists})
  get_filename_component(area_dir ${list} DIRECTORY)
  add_subdirectory(${area_dir})
endforeach()

if(SCANNER_HAVE_FIRMWARE)
  # The cross-built image exists and fits the chip (the build already fails when it does not;
  # this keeps the figures in the test log).
  add_test(NAME firmware_image_fits_atmega328p
    COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=avr-size -DELF=${FIRMWARE_ELF}
            -P ${CMAKE_SOURCE_DIR}/firmware/cmake/check-size.cmake)
  set_tests_properties(firmware_image_fits_atmega328p PROPERTIES LABELS integration)
endif()

# Every tracked C and C++ source is formatted as .clang-format says (scripts/check-format.sh).
find_program(CLANG_FORMAT clang-format)
find_package(Git QUIET)
if(CLANG_FORMAT AND GIT_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  add_test(NAME format.clang_format
    COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${CLANG_FORMAT}
            bash ${CMAKE_SOURCE_DIR}/scripts/check-format.sh)
else()
  add_test(NAME format.clang_format COMMAND ${CMAKE_COMMAND} -E echo
    "SKIP: the format check needs clang-format (Debian package clang-format) and a git checkout")
  set_tests_properties(format.clang_format PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
set_tests_properties(format.clang_format PROPERTIES LABELS unit)

# The host's layers (host/CMakeLists.txt, host/src/README.md): a folder includes only folders
# below it, each CMake list builds only its own folder, the firmware includes no host code.
string(REPLACE ";" "," host_layers "${SCANHOST_LAYERS}")
add_test(NAME layers.host_includes_only_lower_layers
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DLAYERS=${host_layers}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layers.host_includes_only_lower_layers PROPERTIES LABELS unit)

# Every CTest test of the tree has exactly one label of SCANNER_TEST_LABELS, and every exception
# named in a scanner_gtest() call still matches a test (read from the built tree by ctest
# --show-only, so it sees the tests that gtest_discover_tests found at build time).
get_property(label_exceptions GLOBAL PROPERTY SCANNER_LABEL_EXCEPTIONS)
list(JOIN label_exceptions "\n" label_exceptions)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/label_exceptions.txt "${label_exceptions}\n")
string(REPLACE ";" "," known_labels "${SCANNER_TEST_LABELS}")
add_test(NAME labels.every_test_has_one
  COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/label-check -DLABELS=${known_labels}
          -DEXCEPTIONS=${CMAKE_CURRENT_BINARY_DIR}/label_exceptions.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake)
set_tests_properties(labels.every_test_has_one PROPERTIES LABELS unit)
