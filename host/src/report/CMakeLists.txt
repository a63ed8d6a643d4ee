# The scan report: report.html, one self-contained page (the 3D viewer, the summary, the turntable
# and cleanup plots as SVG, the shots' contact sheet) and spin.webp (the result turning, drawn on
# the CPU, libwebpmux), read from what a reconstruction left on disk. three.js and its orbit controls and glTF loader come from Debian's libjs-three (MIT,
# /usr/share/doc/libjs-three/copyright) and are built into scanhost with the viewer's own script
# and style (assets/), so the page needs no network.
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux)
find_path(THREE_JS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT THREE_JS_DIR)
  message(FATAL_ERROR "three.js not found in /usr/share/javascript/three: install Debian's "
    "libjs-three (bash scripts/install-deps.sh does)")
endif()
set(report_assets
  three_js=${THREE_JS_DIR}/three.min.js
  orbit_controls_js=${THREE_JS_DIR}/examples/js/controls/OrbitControls.js
  gltf_loader_js=${THREE_JS_DIR}/examples/js/loaders/GLTFLoader.js
  viewer_js=${CMAKE_CURRENT_SOURCE_DIR}/assets/viewer.js
  report_css=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css)
set(asset_definitions "")
set(asset_files "")
foreach(asset ${report_assets})
  string(REPLACE "=" ";" pair ${asset})
  list(GET pair 0 name)
  list(GET pair 1 file)
  string(TOUPPER ${name} macro)
  list(APPEND asset_definitions "SCANNER_ASSET_${macro}=\"${file}\"")
  list(APPEND asset_files ${file})
endforeach()

add_library(scanhost_report STATIC
  assets.cpp report_data.cpp svg_chart.cpp contact_sheet.cpp viewer_payload.cpp summary.cpp
  spin.cpp html_page.cpp report.cpp)
target_include_directories(scanhost_report PUBLIC ${SCANHOST_SRC})
set_source_files_properties(assets.cpp PROPERTIES COMPILE_DEFINITIONS "${asset_definitions}"
  OBJECT_DEPENDS "${asset_files}")
target_link_libraries(scanhost_report PUBLIC scanhost_colmap scanhost_cloud scanhost_mesh
  scanhost_scanfolder scanhost_util nlohmann_json::nlohmann_json opencv_core PRIVATE fmt::fmt
  opencv_imgproc opencv_imgcodecs PkgConfig::WEBPMUX)
