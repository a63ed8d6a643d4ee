// The report as a browser shows it: report.html opened from file:// in headless Chromium
// (Debian's `chromium`, WebGL on SwiftShader) with every network address unreachable; what the
// page's own self-test wrote (#selftest: points, triangles, plots, thumbnails, script errors,
// requests) and a screenshot of the first screen.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace report_test {

// Why the browser checks cannot run on this machine (no chromium), or nullopt.
std::optional<std::string> browser_missing();

struct OpenedReport {
  nlohmann::json selftest;  // the page's #selftest
  cv::Mat screenshot;       // 1280 x 900, BGR
  std::string dom;          // the page as the browser left it
};

// Throws std::runtime_error when Chromium fails or the page wrote no self-test.
OpenedReport open_in_chromium(const std::filesystem::path& html);

// Only the self-test, in a window `width` pixels wide (headless Chromium's narrowest is 500): its
// pageWidth says whether anything sticks out sideways.
nlohmann::json selftest_at_width(const std::filesystem::path& html, int width);

// What every report passes: no script error, no request but data: URIs, each plot draws the data
// points it declares (and declares some), every shot's picture decodes (gtest expectations).
void expect_sound_page(const OpenedReport& page);

// The grey-level variance of the 3D view in the screenshot (its bottom strip, where the scale bar
// is, left out): near 0 for a blank canvas.
double viewer_variance(const OpenedReport& page);

}  // namespace report_test
