# Unit, integration and end-to-end tests, all registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(protocol_tests
  protocol/fixed_test.cpp
  protocol/line_test.cpp)
target_link_libraries(protocol_tests PRIVATE scanner_protocol GTest::gtest_main)
gtest_discover_tests(protocol_tests)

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
endif()
