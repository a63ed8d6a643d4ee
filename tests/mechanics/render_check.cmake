# One part's test: renders SCAD to STL with openscad (coarse, as params.scad sets it), then checks
# it with admesh (one part, no disconnected facets, no backwards edges) and with stl-check (our
# own edge-manifold check, the bed, gear teeth). Run with cmake -P and -D for each variable below.
foreach(var OPENSCAD OPENSCADPATH SCAD STL STL_CHECK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "render_check.cmake: -D${var}=... is missing")
  endif()
endforeach()

execute_process(
  COMMAND ${CMAKE_COMMAND} -E env OPENSCADPATH=${OPENSCADPATH}
          ${OPENSCAD} --export-format asciistl -o ${STL} ${SCAD}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
# openscad exits 0 after a failed assert() or a warning in some versions: read its messages too.
if(NOT rc EQUAL 0 OR out MATCHES "(ERROR|WARNING):")
  message(FATAL_ERROR "openscad failed on ${SCAD}")
endif()

if(ADMESH)
  execute_process(COMMAND ${ADMESH} ${STL} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "admesh failed on ${STL}:\n${out}")
  endif()
  foreach(want "Number of parts +: +1 " "Total disconnected facets +: +0 +0" "Backwards edges +: +0"
               "Degenerate facets +: +0")
    if(NOT out MATCHES "${want}")
      string(REGEX MATCH "Facet Status.*Normals fixed[^\n]*" stats "${out}")
      message(FATAL_ERROR "admesh: ${STL} fails '${want}':\n${stats}")
    endif()
  endforeach()
  message("admesh: one part, closed, consistently oriented")
endif()

separate_arguments(check_args UNIX_COMMAND "${CHECK_ARGS}")
execute_process(COMMAND ${STL_CHECK} ${STL} ${check_args} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stl-check failed on ${STL}")
endif()
