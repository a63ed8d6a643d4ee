#include "report/assets.h"

// Each file is placed in the binary by the assembler's .incbin, not turned into a C++ array by a
// generator: three.js is 850 kB, which as an array literal would take the compiler long minutes.
#define SCANNER_EMBED(name, file)                                                            \
  __asm__(".section .rodata\n.global scanner_asset_" #name "_begin\nscanner_asset_" #name    \
          "_begin:\n.incbin \"" file "\"\n.global scanner_asset_" #name                      \
          "_end\nscanner_asset_" #name "_end:\n.previous\n");                                \
  extern "C" const char scanner_asset_##name##_begin[];                                      \
  extern "C" const char scanner_asset_##name##_end[];                                        \
  std::string_view name() {                                                                  \
    return {scanner_asset_##name##_begin,                                                    \
            static_cast<size_t>(scanner_asset_##name##_end - scanner_asset_##name##_begin)}; \
  }

namespace report {

SCANNER_EMBED(three_js, SCANNER_ASSET_THREE_JS)
SCANNER_EMBED(orbit_controls_js, SCANNER_ASSET_ORBIT_CONTROLS_JS)
SCANNER_EMBED(gltf_loader_js, SCANNER_ASSET_GLTF_LOADER_JS)
SCANNER_EMBED(viewer_js, SCANNER_ASSET_VIEWER_JS)
SCANNER_EMBED(report_css, SCANNER_ASSET_REPORT_CSS)

}  // namespace report
