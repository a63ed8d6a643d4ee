# scanhost, the Linux command-line host: one library per folder under src/, each built by its own
# CMakeLists.txt, added here bottom-up. A folder includes only folders listed before it
# (host/src/README.md); the layering test (tests/layering) fails on any other include.
find_package(PkgConfig REQUIRED)
set(SCANHOST_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(SCANHOST_LAYERS
    util serial profile config          # the bottom
    geometry colmap scanfolder board camera simavr  # shared services
    capture sfm cloud mesh mvs evaluation report sim  # the stages and the simulator
    pipeline                            # the reconstruction's orchestrator
    app)                                # the command lines
set(SCANHOST_LAYERS ${SCANHOST_LAYERS} PARENT_SCOPE)
foreach(layer ${SCANHOST_LAYERS})
  add_subdirectory(src/${layer})
endforeach()
set(SCANNER_HAVE_SIMAVR ${SCANNER_HAVE_SIMAVR} PARENT_SCOPE)
