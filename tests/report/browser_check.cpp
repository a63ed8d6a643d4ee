#include "browser_check.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "util/process.h"

namespace report_test {
namespace fs = std::filesystem;

namespace {

// Chromium with no network: every host name unresolvable and a proxy nobody listens on.
std::vector<std::string> chromium_args(const fs::path& profile) {
  return {"chromium",
          "--headless",
          "--no-sandbox",  // CI runs as root
          "--enable-unsafe-swiftshader",
          "--use-angle=swiftshader",
          "--user-data-dir=" + profile.string(),
          "--window-size=1280,900",
          "--hide-scrollbars",
          "--virtual-time-budget=20000",
          "--host-resolver-rules=MAP * ~NOTFOUND",
          "--proxy-server=127.0.0.1:9",
          "--no-first-run",
          "--log-level=3",  // its D-Bus complaints would mix with the page on stdout
          "--disable-extensions"};
}

}  // namespace

std::optional<std::string> browser_missing() {
  if (!util::find_program("chromium")) return "chromium is not installed (Debian's chromium)";
  return std::nullopt;
}

OpenedReport open_in_chromium(const fs::path& html) {
  const fs::path profile =
      fs::temp_directory_path() /
      ("report-chromium-" + std::to_string(reinterpret_cast<uintptr_t>(&html)));
  fs::remove_all(profile);
  const std::string url = "file://" + fs::absolute(html).string();
  OpenedReport page;

  std::vector<std::string> dump = chromium_args(profile);
  dump.push_back("--dump-dom");
  dump.push_back(url);
  const auto dumped = util::run_process(dump);
  if (!dumped || dumped->exit_code != 0) {
    throw std::runtime_error("chromium --dump-dom failed: " +
                             (dumped ? dumped->output : "did not start"));
  }
  page.dom = dumped->output;
  const std::string open = "<pre id=\"selftest\" hidden=\"\">";
  const size_t begin = page.dom.find(open);
  const size_t end = begin == std::string::npos ? begin : page.dom.find("</pre>", begin);
  if (end == std::string::npos)
    throw std::runtime_error("the page has no #selftest:\n" + page.dom.substr(0, 2000));
  const std::string text = page.dom.substr(begin + open.size(), end - begin - open.size());
  if (text.empty()) throw std::runtime_error("the page's script never wrote its #selftest");
  page.selftest = nlohmann::json::parse(text);

  const fs::path png = profile / "screenshot.png";
  std::vector<std::string> shoot = chromium_args(profile);
  shoot.push_back("--screenshot=" + png.string());
  shoot.push_back(url);
  const auto shot = util::run_process(shoot);
  page.screenshot = cv::imread(png.string(), cv::IMREAD_COLOR);
  if (!shot || page.screenshot.empty()) {
    throw std::runtime_error("chromium --screenshot failed: " +
                             (shot ? shot->output : "did not start"));
  }
  fs::remove_all(profile);
  return page;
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
