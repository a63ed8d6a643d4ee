// The scripts and the style sheet the report inlines, built into scanhost (report/CMakeLists.txt
// names the files): three.js r111 with its orbit controls and glTF loader (Debian's libjs-three),
// the project's viewer script and the page's style.
#pragma once

#include <string_view>

namespace report {

std::string_view three_js();
std::string_view orbit_controls_js();
std::string_view gltf_loader_js();
std::string_view viewer_js();
std::string_view report_css();

}  // namespace report
