# The mesh library (host/src/mesh): Poisson surfaces of shapes with known volume, the flat
# bottom, the trims (the cloud's support, the visual hull), simplification, colours, and the
# files read back (assimp, admesh, the Khronos glTF validator).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(mesh_shapes STATIC shapes.cpp)
target_link_libraries(mesh_shapes PUBLIC scanhost_cloud)
add_executable(mesh_tests mesh_test.cpp trim_test.cpp view_colors_test.cpp texture_test.cpp)
target_link_libraries(mesh_tests PRIVATE scanhost_mesh mesh_shapes opencv_imgproc GTest::gtest_main)
scanner_gtest(mesh_tests unit)

# admesh and the Khronos validator (node) are programs: integration.
add_executable(mesh_export_tests export_test.cpp)
target_link_libraries(mesh_export_tests PRIVATE scanhost_mesh mesh_shapes scanhost_util
  GTest::gtest_main)
target_compile_definitions(mesh_export_tests PRIVATE
  SCANNER_GLTF_VALIDATOR="${CMAKE_BINARY_DIR}/npm/node_modules/gltf-validator"
  SCANNER_GLB_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/validate_glb.cjs")
scanner_gtest(mesh_export_tests integration
  UNIT MeshFiles.EveryFormatReadsBackWithItsCountsAndColours
       MeshFiles.GlbIsInMetresAndReadsBackInMillimetres)

# `scanhost export`'s command line: each --format name writes that format.
add_executable(mesh_export_command_tests export_command_test.cpp)
target_link_libraries(mesh_export_command_tests PRIVATE scanhost_app mesh_shapes GTest::gtest_main)
scanner_gtest(mesh_export_command_tests unit)

# bench-mesh: the mesh stage on the 80-shot bunny's cloud against PCL's Poisson alone and COLMAP's
# poisson_mesher (bench_mesh.cpp; the scan and its dense stage first, some minutes).
if(TARGET scanhost_sim_camera)
  add_executable(bench_mesh EXCLUDE_FROM_ALL bench_mesh.cpp ../sfm/sim_scan_writer.cpp)
  target_include_directories(bench_mesh PRIVATE ../sfm)
  target_link_libraries(bench_mesh PRIVATE scanhost_pipeline scanhost_sim_camera)
  add_custom_target(bench-mesh COMMAND bench_mesh DEPENDS bench_mesh USES_TERMINAL
    COMMENT "bench-mesh: the mesh stage, PCL's Poisson and COLMAP's poisson_mesher on one cloud")
endif()
