# Mechanics: machine.scad generated from the machine profile (the parts take the gear teeth,
# platter and camera placement from it), and every printable part rendered to STL with openscad.
find_program(OPENSCAD openscad)
set(MECHANICS_SCAD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/scad)
set(MECHANICS_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(machine_scad ${MECHANICS_GENERATED_DIR}/machine.scad)

add_executable(make-machine-scad tools/make_machine_scad.cpp)
target_link_libraries(make-machine-scad PRIVATE scanhost_profile)
add_custom_command(OUTPUT ${machine_scad}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MECHANICS_GENERATED_DIR}
  COMMAND make-machine-scad ${MACHINE_PROFILE} ${machine_scad}
  DEPENDS make-machine-scad ${MACHINE_PROFILE}
  COMMENT "machine.scad from ${MACHINE_PROFILE}")
add_custom_target(mechanics-scad ALL DEPENDS ${machine_scad})

# Every file in scad/parts/ is one printable part (shared modules live in scad/lib/).
file(GLOB MECHANICS_PARTS CONFIGURE_DEPENDS ${MECHANICS_SCAD_DIR}/parts/*.scad)

if(OPENSCAD)
  # Print quality; the tests render the same sources coarser. openscad writes a make-style
  # dependency file, so a part is rendered again when any file it includes changes.
  set(MECHANICS_STL_DIR ${CMAKE_CURRENT_BINARY_DIR}/stl)
  set(stls "")
  foreach(scad ${MECHANICS_PARTS})
    get_filename_component(part ${scad} NAME_WE)
    set(stl ${MECHANICS_STL_DIR}/${part}.stl)
    add_custom_command(OUTPUT ${stl}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${MECHANICS_STL_DIR}
      COMMAND ${CMAKE_COMMAND} -E env OPENSCADPATH=${MECHANICS_GENERATED_DIR}
              ${OPENSCAD} --export-format asciistl -q -D "$fa=3" -D "$fs=0.5"
              -d ${MECHANICS_STL_DIR}/${part}.d -o ${stl} ${scad}
      DEPENDS ${scad} ${machine_scad}
      DEPFILE ${MECHANICS_STL_DIR}/${part}.d
      COMMENT "Rendering ${part}.stl"
      VERBATIM)
    list(APPEND stls ${stl})
  endforeach()
  add_custom_target(mechanics-stl DEPENDS ${stls})
else()
  message(WARNING "openscad not found: the mechanics-stl target and the part tests are skipped "
                  "(install openscad openscad-mcad admesh, or run scripts/install-deps.sh)")
endif()

# For tests/mechanics.
set(OPENSCAD ${OPENSCAD} PARENT_SCOPE)
set(MECHANICS_GENERATED_DIR ${MECHANICS_GENERATED_DIR} PARENT_SCOPE)
set(MECHANICS_PARTS ${MECHANICS_PARTS} PARENT_SCOPE)
