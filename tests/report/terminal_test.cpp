// The terminal at the end of a reconstruction's stages: the dense stereo's per-view lines drawn
// as one bar with the time left on a terminal, every line kept elsewhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "pipeline/progress_lines.h"
#include "util/progress_bar.h"

namespace {

TEST(ProgressBar, FillsInProportionAndSaysTheTimeLeft) {
  EXPECT_EQ(util::progress_bar(0, 10, 10), "[----------]");
  EXPECT_EQ(util::progress_bar(5, 10, 10), "[#####-----]");
  EXPECT_EQ(util::progress_bar(12, 10, 10), "[##########]");
  EXPECT_EQ(util::progress_bar(0, 0, 4), "[####]");
  EXPECT_EQ(util::clock_time(41), "0:41");
  EXPECT_EQ(util::clock_time(3599.6), "60:00");
  EXPECT_EQ(util::clock_time(-3), "0:00");
  EXPECT_EQ(pipeline::ProgressLines::render("mvs", 12, 36, 41, "images/0011.jpg"),
            "mvs [########----------------] 12/36  ETA 0:41  images/0011.jpg");
}

TEST(ProgressLines, OnATerminalTheViewsShareOneLine) {
  std::ostringstream out;
  {
    pipeline::ProgressLines progress(out, true);
    progress("dense: undistorting");
    for (int v = 1; v <= 3; ++v)
      progress("mvs: view " + std::to_string(v) + "/3 images/000" + std::to_string(v) +
               ".jpg, 2 sources");
    progress("mvs: geometric pass kept 100 depths over 3 views");
  }
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("dense: undistorting\n", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;  // undistort, the bar, the pass
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3) << text;
  EXPECT_NE(text.find("\rmvs [########################] 3/3  ETA "), std::string::npos) << text;
  EXPECT_NE(text.find("images/0003.jpg, 2 sources\033[K\nmvs: geometric pass"), std::string::npos)
      << text;
}

TEST(ProgressLines, ElsewhereEveryLineIsKept) {
  std::ostringstream out;
  {
    pipeline::ProgressLines progress(out, false);
    progress("mvs: view 1/2 a.jpg");
    progress("mvs: view 2/2 b.jpg");
  }
  EXPECT_EQ(out.str(), "mvs: view 1/2 a.jpg\nmvs: view 2/2 b.jpg\n");
}

}  // namespace
