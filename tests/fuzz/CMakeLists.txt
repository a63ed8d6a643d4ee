# libFuzzer target for the protocol's line parser, built with Debian's clang (libFuzzer ships in
# libclang-rt-14-dev), and a short fuzzing run as a test.
find_program(CLANGXX clang++)
if(NOT CLANGXX)
  message(WARNING "clang++ not found: the protocol fuzz target is skipped (install clang)")
  return()
endif()

file(GLOB protocol_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/protocol/src/protocol/*.cpp)
set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/line_reader_fuzz.cpp ${protocol_sources})
set(fuzz_binary ${CMAKE_CURRENT_BINARY_DIR}/line_reader_fuzzer)
add_custom_command(OUTPUT ${fuzz_binary}
  COMMAND ${CLANGXX} -std=c++14 -g -O1 -Wall -Wextra -Werror
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -I${CMAKE_SOURCE_DIR}/protocol/src ${fuzz_sources} -o ${fuzz_binary}
  DEPENDS ${fuzz_sources}
  COMMENT "libFuzzer target line_reader_fuzzer")
add_custom_target(line_reader_fuzz ALL DEPENDS ${fuzz_binary})

# A bounded smoke run: new inputs go to a scratch corpus in the build tree, never the sources.
add_test(NAME protocol_fuzz_smoke
  COMMAND sh -c "rm -rf corpus && mkdir corpus && exec \"$0\" -runs=2000000 -max_total_time=30 -max_len=300 -timeout=5 corpus \"$1\""
          ${fuzz_binary} ${CMAKE_CURRENT_SOURCE_DIR}/seeds
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(protocol_fuzz_smoke PROPERTIES TIMEOUT 300 LABELS integration)
