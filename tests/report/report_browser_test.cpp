// A report that has to say something went wrong: the reconstruction of three blank photographs
// fails, and its report.html still opens offline in Chromium, shows the shots and says why.
// (The report of a whole simulator scan is opened by DenseBunny.AQuickUncalibratedScan...; that
// of a sparse-only one by SimScan.ARejectedFirstPair...)
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <sstream>

#include "browser_check.h"
#include "pipeline/reconstruction.h"
#include "util/process.h"

namespace {
namespace fs = std::filesystem;

TEST(ReportInBrowser, AFailedReconstructionStillOpensAndSaysWhy) {
  if (const auto missing = report_test::browser_missing()) GTEST_SKIP() << *missing;
  if (!util::find_program("colmap")) GTEST_SKIP() << "colmap is not installed";
  const fs::path root =
      fs::temp_directory_path() /
      ("report-failed-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(root);
  fs::create_directories(root / "blank");
  for (int i = 0; i < 3; ++i) {
    cv::imwrite((root / "blank" / ("shot" + std::to_string(i) + ".jpg")).string(),
                cv::Mat(240, 320, CV_8UC3, cv::Scalar(120, 120, 120)));
  }
  pipeline::ReconstructCommand command;
  command.input = root / "blank";
  command.out = root / "ws";
  command.uncalibrated = true;
  std::ostringstream out, err;
  ASSERT_EQ(pipeline::run_reconstruct(command, out, err), 1) << out.str() << err.str();
  ASSERT_TRUE(fs::is_regular_file(root / "ws" / "report.html")) << out.str() << err.str();
  // The terminal names the report and its verdict.
  EXPECT_NE(out.str().find("report: " + (root / "ws" / "report.html").string()), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("\nfailed: the sparse stage failed: "), std::string::npos) << out.str();

  const report_test::OpenedReport page = report_test::open_in_chromium(root / "ws" / "report.html");
  report_test::expect_sound_page(page);
  EXPECT_EQ(page.selftest["thumbnails"], 3) << page.selftest.dump();
  EXPECT_FALSE(page.selftest.contains("canvas")) << "a failed run has nothing to show in 3D";
  EXPECT_NE(page.dom.find("class=\"verdict fail\""), std::string::npos);
  EXPECT_NE(page.dom.find("The reconstruction did not finish: the sparse stage failed:"),
            std::string::npos);
  fs::remove_all(root);
}

}  // namespace
