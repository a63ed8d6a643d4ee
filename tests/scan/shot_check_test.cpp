#include "capture/shot_check.h"

#include <gtest/gtest.h>

#include "fake_turntable.h"

namespace {

TEST(ShotCheck, MeasuresSharpnessAndExposure) {
  const capture::ShotQuality sharp = capture::measure_shot(fakes::platter_image(10));
  const capture::ShotQuality blurred = capture::measure_shot(fakes::platter_image(10, 6));
  ASSERT_TRUE(sharp.decoded);
  EXPECT_EQ(sharp.width, 200);
  EXPECT_EQ(sharp.height, 150);
  EXPECT_GT(sharp.sharpness, 5 * blurred.sharpness);
  EXPECT_GT(sharp.mean_level, 60);
  EXPECT_LT(sharp.mean_level, 200);
  EXPECT_LT(capture::measure_shot(fakes::platter_image(10, 0, 0.05)).mean_level, 15);
}

TEST(ShotCheck, RejectsUndecodableAndTruncatedImages) {
  std::vector<uint8_t> jpeg = fakes::platter_image(0);
  capture::ShotChecker checker({});
  EXPECT_FALSE(checker.problem(capture::measure_shot(jpeg)));
  jpeg.resize(jpeg.size() / 2);
  EXPECT_FALSE(capture::measure_shot(jpeg).decoded) << "a JPEG without its end marker is cut short";
  EXPECT_EQ(*checker.problem(capture::measure_shot(jpeg)), "the image does not decode");
  EXPECT_FALSE(capture::measure_shot({'n', 'o', 'p', 'e'}).decoded);
  EXPECT_FALSE(capture::measure_shot({}).decoded);
}

TEST(ShotCheck, ExposureOutOfRangeIsRejected) {
  capture::ShotChecker checker({});
  const auto dark = checker.problem(capture::measure_shot(fakes::platter_image(0, 0, 0.05)));
  ASSERT_TRUE(dark);
  EXPECT_NE(dark->find("exposure out of range"), std::string::npos);
  const auto white = checker.problem(capture::measure_shot(fakes::platter_image(0, 0, 3.0)));
  ASSERT_TRUE(white);
  EXPECT_NE(white->find("exposure"), std::string::npos) << *white;
}

TEST(ShotCheck, BlurIsJudgedAgainstTheRunningMedian) {
  capture::ShotChecker checker({});
  const capture::ShotQuality blurred = capture::measure_shot(fakes::platter_image(0, 6));
  EXPECT_FALSE(checker.problem(blurred)) << "nothing to compare with before the first shot";
  for (double angle : {0.0, 4.5, 9.0}) checker.accept(capture::measure_shot(fakes::platter_image(angle)).sharpness);
  const auto problem = checker.problem(blurred);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("blurred"), std::string::npos);
  EXPECT_FALSE(checker.problem(capture::measure_shot(fakes::platter_image(13.5))));
}

TEST(ShotCheck, RunningMedianIsTheMiddleValue) {
  capture::ShotChecker checker({});
  EXPECT_EQ(checker.running_median(), 0);
  for (double s : {5.0, 100.0, 7.0, 6.0, 1000.0}) checker.accept(s);
  EXPECT_EQ(checker.running_median(), 7.0);
}

}  // namespace
