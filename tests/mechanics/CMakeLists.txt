# Mechanics: every printable part rendered and checked (closed manifold, fits the bed, gear teeth
# equal to the machine profile's), the wiring table against the firmware's pin map, the BOM.
find_package(CLI11 CONFIG REQUIRED)
find_library(LIBCSV csv REQUIRED)
find_program(ADMESH admesh)

add_library(mechanics_checks STATIC stl_mesh.cpp csv_table.cpp)
target_include_directories(mechanics_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mechanics_checks PUBLIC ${LIBCSV})

add_executable(stl-check stl_check_main.cpp)
target_link_libraries(stl-check PRIVATE mechanics_checks scanhost_profile CLI11::CLI11)

set(mechanics_dir ${CMAKE_SOURCE_DIR}/mechanics)
add_executable(mechanics_tests stl_mesh_test.cpp pins_test.cpp bom_test.cpp)
target_link_libraries(mechanics_tests PRIVATE mechanics_checks GTest::gtest_main)
target_compile_definitions(mechanics_tests PRIVATE
  CPU_MAP_H="${CMAKE_SOURCE_DIR}/firmware/src/avr/cpu_map.h"
  PINS_CSV="${mechanics_dir}/wiring/pins.csv"
  WIRING_SVG="${mechanics_dir}/wiring/wiring.svg"
  BOM_CSV="${mechanics_dir}/bom/bom.csv"
  SCAD_PARTS_DIR="${mechanics_dir}/scad/parts"
  PARAMS_SCAD="${mechanics_dir}/scad/params.scad")
scanner_gtest(mechanics_tests unit TEST_PREFIX "mechanics.")

# make-machine-scad refuses a bad profile with a message naming the key, and writes nothing.
add_test(NAME mechanics_machine_scad_rejects_bad_profile
  COMMAND make-machine-scad ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_teeth.toml
          ${CMAKE_CURRENT_BINARY_DIR}/bad/machine.scad)
set_tests_properties(mechanics_machine_scad_rejects_bad_profile PROPERTIES WILL_FAIL ON LABELS integration)
add_test(NAME mechanics_machine_scad_bad_profile_message
  COMMAND make-machine-scad ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_teeth.toml
          ${CMAKE_CURRENT_BINARY_DIR}/bad/machine.scad)
set_tests_properties(mechanics_machine_scad_bad_profile_message PROPERTIES LABELS integration
  PASS_REGULAR_EXPRESSION "bad_teeth.toml: \\[gear\\] motor_teeth must divide")

# The build volume every part must fit, from params.scad (the one place it is named).
file(STRINGS ${mechanics_dir}/scad/params.scad bed_lines REGEX "^bed_(size|height) *= *[0-9]+;")
string(REGEX MATCH "bed_size *= *([0-9]+)" _ "${bed_lines}")
set(bed_size ${CMAKE_MATCH_1})
string(REGEX MATCH "bed_height *= *([0-9]+)" _ "${bed_lines}")
set(bed_height ${CMAKE_MATCH_1})
if(NOT bed_size OR NOT bed_height)
  message(FATAL_ERROR "mechanics/scad/params.scad must set bed_size and bed_height")
endif()

if(NOT OPENSCAD)
  message(WARNING "openscad not found: the mechanics part tests are skipped")
  return()
endif()
foreach(scad ${MECHANICS_PARTS})
  get_filename_component(part ${scad} NAME_WE)
  set(check_args "--bed ${bed_size} --max-height ${bed_height}")
  if(part STREQUAL "platter_gear")
    string(APPEND check_args " --profile ${MACHINE_PROFILE} --gear platter")
  elseif(part STREQUAL "platter_sector")
    string(APPEND check_args " --profile ${MACHINE_PROFILE} --platter")
  elseif(part MATCHES "^pinion_")
    string(APPEND check_args " --profile ${MACHINE_PROFILE} --gear motor")
  endif()
  add_test(NAME mechanics_part_${part}
    COMMAND ${CMAKE_COMMAND} -DOPENSCAD=${OPENSCAD} -DOPENSCADPATH=${MECHANICS_GENERATED_DIR}
            -DSCAD=${scad} -DSTL=${CMAKE_CURRENT_BINARY_DIR}/${part}.stl -DADMESH=${ADMESH}
            -DSTL_CHECK=$<TARGET_FILE:stl-check> "-DCHECK_ARGS=${check_args}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/render_check.cmake)
  # The 96-tooth gear takes about half a minute to render on one core.
  if(part STREQUAL "platter_gear")
    set_tests_properties(mechanics_part_${part} PROPERTIES LABELS integration TIMEOUT 300)
  else()
    set_tests_properties(mechanics_part_${part} PROPERTIES LABELS integration TIMEOUT 120)
  endif()
endforeach()

# Nothing that turns touches what stands still, the gear pair included (checks/interference.scad):
# with the home flag over its switch (stepper), and with a sector's rib over the pinion (DC).
# The only test of the parts together; CGAL takes 30-60 s for each on one core.
foreach(check stepper:120 dc:315)
  string(REPLACE ":" ";" check ${check})
  list(GET check 0 motor)
  list(GET check 1 turn)
  add_test(NAME mechanics_interference_${motor}_${turn}
    COMMAND ${CMAKE_COMMAND} -E env OPENSCADPATH=${MECHANICS_GENERATED_DIR}
            ${OPENSCAD} -D "motor=\"${motor}\"" -D turn=${turn}
            -o ${CMAKE_CURRENT_BINARY_DIR}/interference_${motor}_${turn}.stl
            ${mechanics_dir}/scad/checks/interference.scad)
  set_tests_properties(mechanics_interference_${motor}_${turn} PROPERTIES LABELS integration
    TIMEOUT 600 PASS_REGULAR_EXPRESSION "Current top level object is empty"
    FAIL_REGULAR_EXPRESSION "WARNING:|ERROR:")
endforeach()
# The check can fail: the pinion half a tooth out of phase collides with the gear.
add_test(NAME mechanics_interference_shows_a_tooth_collision
  COMMAND ${CMAKE_COMMAND} -E env OPENSCADPATH=${MECHANICS_GENERATED_DIR}
          ${OPENSCAD} -D gears_only=true -D turn=0 -D "phase_error=180/gear_motor_teeth"
          -o ${CMAKE_CURRENT_BINARY_DIR}/interference_collision.stl
          ${mechanics_dir}/scad/checks/interference.scad)
set_tests_properties(mechanics_interference_shows_a_tooth_collision PROPERTIES LABELS integration
  TIMEOUT 300 PASS_REGULAR_EXPRESSION "Volumes: +[2-9]" FAIL_REGULAR_EXPRESSION "top level object is empty|ERROR:")
