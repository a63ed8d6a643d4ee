// The report's parts without a browser: the SVG plots declare and draw their data, base64, the
// viewer's quantised cloud, the summary's warnings and verdict, a hostile name kept out of the
// page's scripts, and what is read from a workspace with a broken piece.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "pipeline/reconstruction.h"
#include "report/html_page.h"
#include "report/report.h"
#include "report/report_data.h"
#include "report/spin.h"
#include "report/summary.h"
#include "report/svg_chart.h"
#include "report/viewer_payload.h"
#include "util/base64.h"

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string base64_decode(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  uint32_t bits = 0;
  int held = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = bits << 6 | uint32_t(alphabet.find(c));
    held += 6;
    if (held >= 8) {
      held -= 8;
      out += char((bits >> held) & 0xff);
    }
  }
  return out;
}

TEST(SvgChart, ScatterDeclaresAndDrawsEachDataPointButNotItsGuides) {
  report::Series a{"a & b", "#123456", {{0, 0}, {1, 2}, {2, 1}}, true, {}};
  report::Series b{"b", "#654321", {{3, 3}, {4, -1}}, true, {"first", "second"}};
  report::Series ring{"ring", "#000000", {{0, 0}, {1, 1}, {2, 0}}, false, {}};
  const std::string svg = report::scatter_chart({"plot-x", "A <title>", "x", "y"}, {a, b, ring});
  EXPECT_NE(svg.find("id=\"plot-x\" data-count=\"5\""), std::string::npos) << svg;
  EXPECT_EQ(count_of(svg, "<circle class=\"point\""), 5u);
  EXPECT_EQ(count_of(svg, "class=\"guide\""), 1u);
  EXPECT_NE(svg.find("<title>second</title>"), std::string::npos);
  EXPECT_NE(svg.find("A &lt;title&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("A <title>"), std::string::npos);
  EXPECT_NE(svg.find("a &amp; b"), std::string::npos);
}

TEST(SvgChart, HistogramBinsEveryValueOnce) {
  std::vector<double> values;
  for (int i = 0; i < 1000; ++i) values.push_back(i % 97 * 0.1);  // 0 .. 9.6
  const std::string svg = report::histogram({"plot-h", "H"}, values, 12, 0, 5);
  EXPECT_EQ(count_of(svg, "<rect class=\"bar\""), 12u);
  // Each bar's title ends in its count; together they hold every value (above 5: the last bin).
  const std::regex count(": ([0-9]+)</title>");
  size_t total = 0;
  for (auto m = std::sregex_iterator(svg.begin(), svg.end(), count); m != std::sregex_iterator();
       ++m)
    total += std::stoul((*m)[1]);
  EXPECT_EQ(total, values.size());
}

TEST(SvgChart, BarChartHasOneBarPerEntryWithItsText) {
  const std::string svg = report::bar_chart(
      {"plot-b", "B"}, {{"fused", 22996, ""}, {"after sor", 15645, "15645 left"}});
  EXPECT_EQ(count_of(svg, "<rect class=\"bar\""), 2u);
  EXPECT_NE(svg.find(">22996<"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">15645 left<"), std::string::npos);
}

TEST(SvgChart, NiceTicksStepByOneTwoOrFive) {
  EXPECT_EQ(report::nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(report::nice_ticks(-0.37, 0.31, 4), (std::vector<double>{-0.2, 0, 0.2}));
  EXPECT_EQ(report::nice_ticks(0, 360, 6), (std::vector<double>{0, 100, 200, 300}));
  EXPECT_TRUE(report::nice_ticks(1, 1, 5).empty());
}

TEST(Base64, EncodesTheRfcVectors) {
  EXPECT_EQ(util::base64_encode(""), "");
  EXPECT_EQ(util::base64_encode("f"), "Zg==");
  EXPECT_EQ(util::base64_encode("fo"), "Zm8=");
  EXPECT_EQ(util::base64_encode("foo"), "Zm9v");
  EXPECT_EQ(util::base64_encode("foobar"), "Zm9vYmFy");
  const std::string bytes("\x00\xff\x10\x80\x7f", 5);
  EXPECT_EQ(util::base64_encode(bytes), "AP8QgH8=");
  EXPECT_EQ(base64_decode(util::base64_encode(bytes)), bytes);
}

report::ReportData a_cloud_of(size_t n) {
  report::ReportData data;
  cloud::PointCloud cloud;
  for (size_t i = 0; i < n; ++i) {
    cloud.points.emplace_back(std::sin(i * 0.1f) * 40, std::cos(i * 0.3f) * 25, i * 0.05f);
    cloud.colors.push_back({uint8_t(i), uint8_t(2 * i), 7});
  }
  data.cloud = cloud;
  data.units = "mm";
  return data;
}

TEST(ViewerPayload, DecimatedCloudKeepsEachPointWithinItsQuantum) {
  const report::ReportData data = a_cloud_of(1000);
  report::ViewerOptions options;
  options.max_points = 300;
  const json payload = report::viewer_payload(data, options);
  const json& c = payload["cloud"];
  ASSERT_EQ(c["count"], 300);
  EXPECT_EQ(c["total"], 1000);
  EXPECT_EQ(c["kind"], "dense");
  const std::string positions = base64_decode(c["positions"]);
  const std::string colors = base64_decode(c["colors"]);
  ASSERT_EQ(positions.size(), 300u * 3 * 2);
  ASSERT_EQ(colors.size(), 300u * 3);
  for (size_t k = 0; k < 300; ++k) {
    const size_t i = k * 1000 / 300;
    for (int a = 0; a < 3; ++a) {
      uint16_t q;
      std::memcpy(&q, positions.data() + 2 * (3 * k + a), 2);
      const double lo = c["min"][a], hi = c["max"][a];
      EXPECT_NEAR(lo + q / 65535.0 * (hi - lo), data.cloud->points[i][a], (hi - lo) / 65535.0);
    }
    EXPECT_EQ(uint8_t(colors[3 * k]), data.cloud->colors[i][0]);
  }
}

report::Shot shot(const std::string& name, double commanded, std::optional<double> reported,
                  std::optional<double> ring_error, bool registered) {
  report::Shot s;
  s.name = name;
  s.commanded_deg = commanded;
  s.angle_error_deg = ring_error;
  s.registered = registered;
  scanfolder::ShotRecord r;
  r.file = name;
  r.commanded_deg = commanded;
  r.reported_deg = reported;
  s.record = r;
  return s;
}

TEST(Summary, WarnsOfSlippedUnregisteredAndEmptyMaskedShots) {
  report::ReportData data;
  data.input = "/scans/cup";
  data.is_scan_folder = true;
  data.metrics = {{"registered_images", 3},
                  {"images", 4},
                  {"mode", "calibrated"},
                  {"points", 100},
                  {"initial_pair", nullptr}};
  data.shots = {shot("0.jpg", 0, 0.0, 0.1, true), shot("1.jpg", 90, 92.0, 0.2, true),
                shot("2.jpg", 180, 180.0, -1.5, true),
                shot("3.jpg", 270, 270.0, std::nullopt, false)};
  const report::Summary s = report::summarize(data, {0.2, 0.005, std::nullopt, 0.3});
  ASSERT_FALSE(s.failure);
  const std::string all = [&] {
    std::string text;
    for (const std::string& w : s.warnings) text += w + "\n";
    return text;
  }();
  EXPECT_NE(all.find("2 shots slipped"), std::string::npos) << all;
  EXPECT_NE(all.find("1.jpg, 2.jpg"), std::string::npos) << all;
  EXPECT_NE(all.find("1 shot not registered: 3.jpg"), std::string::npos) << all;
  EXPECT_NE(all.find("1 mask kept almost nothing"), std::string::npos) << all;
  // The mapper chose its own first pair, but not because the chosen one failed: no warning.
  EXPECT_EQ(all.find("first pair"), std::string::npos) << all;
  data.metrics["stages"].push_back({{"name", "mapping-any-pair"}, {"seconds", 1}});
  const report::Summary retried = report::summarize(data, {0.2, 0.005, std::nullopt, 0.3});
  ASSERT_EQ(retried.warnings.size(), s.warnings.size() + 1);
  EXPECT_NE(retried.warnings[2].find("first pair chosen from the angles gave the mapper no model"),
            std::string::npos)
      << retried.warnings[2];
  EXPECT_EQ(s.verdict.rfind("done with 3 warnings", 0), 0u) << s.verdict;
}

TEST(Summary, AFailedRunSaysWhereAndWhy) {
  report::ReportData data;
  data.input = "/scans/cup";
  data.metrics = {{"failure", {{"stage", "dense"}, {"message", "no depth map was written"}}}};
  const report::Summary s = report::summarize(data, {});
  ASSERT_TRUE(s.failure);
  EXPECT_EQ(s.verdict, "failed: the dense stage failed: no depth map was written");
  report::ReportData nothing;
  nothing.input = "/scans/cup";
  EXPECT_EQ(report::summarize(nothing, {}).verdict.rfind("failed: no metrics.json", 0), 0u);
}

TEST(Summary, AGoodRunHasNoWarnings) {
  report::ReportData data = a_cloud_of(10);
  data.input = "/scans/cup";
  data.metrics = {
      {"registered_images", 1},
      {"images", 1},
      {"mode", "calibrated"},
      {"mesh", {{"watertight", true}, {"triangles", 10}, {"components", 1}, {"units", "mm"}}}};
  data.shots = {shot("0.jpg", 0, 0.0, 0.05, true)};
  const report::Summary s = report::summarize(data, {0.2});
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.verdict, "good: 1 of 1 shots registered, 10 points, watertight mesh");
}

TEST(ReportPage, AHostileNameStaysText) {
  report::ReportData data = a_cloud_of(50);
  const std::string hostile = "</script><script>alert(1)</script>.jpg";
  data.input = "/scans/" + hostile;
  data.metrics = json::object();
  report::ViewPose view;
  view.name = hostile;
  data.views = {view};
  report::Shot s = shot(hostile, 0, 0.0, 0.0, true);
  s.record->rejected = {"<img src=x onerror=alert(2)>"};
  data.shots = {s};
  const report::Page page = report::render_page(data, {});
  EXPECT_EQ(page.html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(page.html.find("<img src=x"), std::string::npos);
  // The error catcher, the data, three.js, its controls and loader, the viewer: no other.
  EXPECT_EQ(count_of(page.html, "<script"), 6u);
  EXPECT_EQ(count_of(page.html, "</script>"), 6u);
}

// A closed box, `x` by `y` by `z`, its foot at z = 0, red.
cloud::TriangleMesh a_box(float x, float y, float z) {
  cloud::TriangleMesh box;
  for (int i = 0; i < 8; ++i)
    box.vertices.emplace_back(i & 1 ? x / 2 : -x / 2, i & 2 ? y / 2 : -y / 2, i & 4 ? z : 0);
  box.colors.assign(8, {220, 30, 30});
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) box.triangles.emplace_back(f[0], f[1], f[2]);
  return box;
}

// The columns of `frame` that hold anything but the background.
int silhouette_width(const cv::Mat& frame) {
  int first = frame.cols, last = -1;
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x)
      if (frame.at<cv::Vec3b>(y, x) != frame.at<cv::Vec3b>(0, 0))
        first = std::min(first, x), last = std::max(last, x);
  return last - first + 1;
}

TEST(Spin, TurnsRoundTheAxisAndShadesTheObjectsColour) {
  report::SpinOptions options;
  options.frames = 8;
  options.width = 160;
  options.height = 120;
  const std::vector<cv::Mat> frames = report::spin_frames(a_box(100, 20, 40), options);
  ASSERT_EQ(frames.size(), 8u);
  // From -y (frame 0) the box's long side faces the camera; a quarter turn on, its end.
  EXPECT_GT(silhouette_width(frames[0]), 2 * silhouette_width(frames[2]));
  EXPECT_NEAR(silhouette_width(frames[0]), silhouette_width(frames[4]), 2);
  // Red, lit: the centre pixel is the box's colour times a shade in 0.3 .. 1.
  const cv::Vec3b centre = frames[0].at<cv::Vec3b>(60, 80);
  EXPECT_GT(centre[2], 0.3 * 220 - 1);
  EXPECT_LT(centre[0], centre[2] / 3);
}

TEST(Spin, EncodesOneAnimationFramePerView) {
  report::SpinOptions options;
  options.frames = 5;
  options.width = 64;
  options.height = 48;
  cloud::PointCloud points;
  for (int i = 0; i < 500; ++i) points.points.emplace_back(i % 10, i / 10 % 10, i / 100);
  const std::string webp =
      report::encode_webp_animation(report::spin_frames(points, options), options);
  ASSERT_GT(webp.size(), 12u);
  EXPECT_EQ(webp.substr(0, 4), "RIFF");
  EXPECT_EQ(webp.substr(8, 4), "WEBP");
  EXPECT_EQ(count_of(webp, "ANIM"), 1u);
  EXPECT_EQ(count_of(webp, "ANMF"), 5u);
  EXPECT_THROW(report::encode_webp_animation({}, options), std::runtime_error);
}

// A plain folder of two images and a workspace whose cloud.ply is broken.
struct BrokenWorkspace {
  // One folder per test and process: ctest runs this file's tests side by side.
  fs::path root = fs::temp_directory_path() /
                  ("report-broken-" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "-" + std::to_string(::getpid()));
  BrokenWorkspace() {
    fs::remove_all(root);
    fs::create_directories(root / "images");
    fs::create_directories(root / "ws");
    for (const char* name : {"a.jpg", "b.jpg"})
      cv::imwrite((root / "images" / name).string(),
                  cv::Mat(60, 80, CV_8UC3, cv::Scalar(40, 90, 200)));
    std::ofstream(root / "ws" / "cloud.ply") << "ply\nformat ascii 1.0\nelement vertex 5\n";
    std::ofstream(root / "ws" / "metrics.json")
        << json{{"registered_images", 2}, {"images", 2}, {"mode", "incremental"}}.dump();
    std::ofstream(root / "ws" / ".scanhost-workspace") << "scanhost\n";
  }
  ~BrokenWorkspace() { fs::remove_all(root); }
};

TEST(ReportData, ABrokenPieceIsNamedAndTheReportStillWritten) {
  BrokenWorkspace w;
  const report::ReportResult result = report::write_report(w.root / "images", w.root / "ws");
  ASSERT_TRUE(fs::is_regular_file(result.path));
  EXPECT_FALSE(result.failed);
  std::ifstream in(result.path);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<li>could not read cloud.ply: "), std::string::npos);
  EXPECT_EQ(count_of(html, "<figure class=\"shot"), 2u);
  EXPECT_EQ(count_of(html, "src=\"data:image/jpeg;base64,"), 2u);
}

// A run refused for its input (here a JPEG cut short) writes nothing into the workspace an
// earlier run left: its metrics.json and report stay.
TEST(FailureRecord, ARunRefusedForItsInputLeavesTheEarlierWorkspaceAsItWas) {
  BrokenWorkspace w;
  std::ofstream(w.root / "images" / "b.jpg", std::ios::trunc) << "\xff\xd8 not the rest";
  std::ofstream(w.root / "ws" / "report.html") << "the earlier report";
  pipeline::ReconstructCommand command;
  command.input = w.root / "images";
  command.out = w.root / "ws";
  std::ostringstream out, err;
  ASSERT_EQ(pipeline::run_reconstruct(command, out, err), 1) << out.str();
  EXPECT_NE(err.str().find("b.jpg"), std::string::npos) << err.str();
  std::ifstream metrics(w.root / "ws" / "metrics.json");
  EXPECT_EQ(json::parse(metrics)["mode"], "incremental") << "metrics.json was rewritten";
  std::ifstream report(w.root / "ws" / "report.html");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>()),
            "the earlier report");
}

TEST(ReportData, NoWorkspaceIsAnError) {
  BrokenWorkspace w;
  EXPECT_THROW(report::read_report_data(w.root / "images", w.root / "nowhere"), std::runtime_error);
}

}  // namespace
