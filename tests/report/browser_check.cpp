#include "browser_check.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "util/process.h"

namespace report_test {
namespace fs = std::filesystem;

namespace {

// Chromium with no network: every host name unresolvable and a proxy nobody listens on.
std::vector<std::string> chromium_args(const fs::path& profile, int width = 1280,
                                       int height = 900) {
  return {"chromium",
          "--headless",
          "--no-sandbox",  // CI runs as root
          "--enable-unsafe-swiftshader",
          "--use-angle=swiftshader",
          "--user-data-dir=" + profile.string(),
          "--window-size=" + std::to_string(width) + "," + std::to_string(height),
          "--hide-scrollbars",
          "--virtual-time-budget=20000",
          "--host-resolver-rules=MAP * ~NOTFOUND",
          "--proxy-server=127.0.0.1:9",
          "--no-first-run",
          "--log-level=3",  // its D-Bus complaints would mix with the page on stdout
          "--disable-extensions"};
}

fs::path profile_for(const fs::path& html) {
  return fs::temp_directory_path() / ("report-chromium-" + std::to_string(::getpid()) + "-" +
                                      html.parent_path().filename().string());
}

// The page's DOM after its scripts ran, and the #selftest it wrote.
std::pair<std::string, nlohmann::json> dump(const fs::path& html, const fs::path& profile,
                                            int width, int height) {
  std::vector<std::string> args = chromium_args(profile, width, height);
  args.push_back("--dump-dom");
  args.push_back("file://" + fs::absolute(html).string());
  const auto dumped = util::run_process(args);
  if (!dumped || dumped->exit_code != 0) {
    throw std::runtime_error("chromium --dump-dom failed: " +
                             (dumped ? dumped->output : "did not start"));
  }
  const std::string& dom = dumped->output;
  const std::string open = "<pre id=\"selftest\" hidden=\"\">";
  const size_t begin = dom.find(open);
  const size_t end = begin == std::string::npos ? begin : dom.find("</pre>", begin);
  if (end == std::string::npos) {
    throw std::runtime_error("the page has no #selftest:\n" + dom.substr(0, 2000));
  }
  const std::string text = dom.substr(begin + open.size(), end - begin - open.size());
  if (text.empty()) throw std::runtime_error("the page's script never wrote its #selftest");
  return {dom, nlohmann::json::parse(text)};
}

}  // namespace

std::optional<std::string> browser_missing() {
  if (!util::find_program("chromium")) return "chromium is not installed (Debian's chromium)";
  return std::nullopt;
}

OpenedReport open_in_chromium(const fs::path& html) {
  const fs::path profile = profile_for(html);
  fs::remove_all(profile);
  OpenedReport page;
  std::tie(page.dom, page.selftest) = dump(html, profile, 1280, 900);
  const fs::path png = profile / "screenshot.png";
  std::vector<std::string> shoot = chromium_args(profile);
  shoot.push_back("--screenshot=" + png.string());
  shoot.push_back("file://" + fs::absolute(html).string());
  const auto shot = util::run_process(shoot);
  page.screenshot = cv::imread(png.string(), cv::IMREAD_COLOR);
  if (!shot || page.screenshot.empty()) {
    throw std::runtime_error("chromium --screenshot failed: " +
                             (shot ? shot->output : "did not start"));
  }
  fs::remove_all(profile);
  return page;
}

nlohmann::json selftest_at_width(const fs::path& html, int width) {
  const fs::path profile = profile_for(html);
  fs::remove_all(profile);
  nlohmann::json selftest = dump(html, profile, width, 844).second;
  fs::remove_all(profile);
  return selftest;
}

void expect_sound_page(const OpenedReport& page) {
  const nlohmann::json& t = page.selftest;
  EXPECT_TRUE(t.value("ready", false)) << t.dump();
  EXPECT_EQ(t["errors"], nlohmann::json::array()) << t.dump();
  EXPECT_EQ(t["requests"], nlohmann::json::array()) << t.dump();
  for (const auto& [id, plot] : t["plots"].items()) {
    EXPECT_GT(plot["count"].get<int>(), 0) << id;
    EXPECT_EQ(plot["drawn"], plot["count"]) << id;
  }
  EXPECT_EQ(t["thumbnailsLoaded"], t["thumbnails"]) << t.dump();
}

double viewer_variance(const OpenedReport& page) {
  const nlohmann::json& c = page.selftest.at("canvas");
  cv::Rect rect(int(c.at("x").get<double>()), int(c.at("y").get<double>()),
                int(c.at("width").get<double>()), int(0.85 * c.at("height").get<double>()));
  rect &= cv::Rect(0, 0, page.screenshot.cols, page.screenshot.rows);
  if (rect.area() == 0) return 0;
  cv::Mat grey;
  cv::cvtColor(page.screenshot(rect), grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, deviation;
  cv::meanStdDev(grey, mean, deviation);
  return deviation[0] * deviation[0];
}

}  // namespace report_test
