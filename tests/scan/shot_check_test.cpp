#include "capture/shot_check.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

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
  for (double angle : {0.0, 4.5, 9.0})
    checker.accept(capture::measure_shot(fakes::platter_image(angle)).sharpness);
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

// A 1920x1080 view of random texture, sharp or blurred, as JPEG.
std::vector<uint8_t> large_image(double blur) {
  cv::Mat image(1080, 1920, CV_8UC1);
  cv::theRNG().state = 7;
  cv::randu(image, 40, 220);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.0 + blur);
  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
  return jpeg;
}

TEST(ShotCheck, DamagedDataIsRejectedThoughOpenCvDecodesIt) {
  std::vector<uint8_t> jpeg = fakes::platter_image(0);
  const size_t middle = jpeg.size() / 2;
  jpeg[middle] = 0xFF;  // a restart marker inside the entropy-coded data: the rest is lost
  jpeg[middle + 1] = 0xD3;
  ASSERT_EQ(jpeg[jpeg.size() - 1], 0xD9) << "the end marker is still there";
  EXPECT_FALSE(cv::imdecode(jpeg, cv::IMREAD_GRAYSCALE).empty()) << "OpenCV fills the damage grey";
  EXPECT_FALSE(capture::measure_shot(jpeg).decoded);
}

TEST(ShotCheck, LargeImagesAreMeasuredAtReducedSize) {
  const capture::ShotQuality sharp = capture::measure_shot(large_image(0));
  const capture::ShotQuality blurred = capture::measure_shot(large_image(2));
  ASSERT_TRUE(sharp.decoded);
  EXPECT_EQ(sharp.width, 1920);
  EXPECT_EQ(sharp.height, 1080);
  EXPECT_EQ(sharp.scale, 2) << "960 pixels across are enough";
  EXPECT_GT(sharp.sharpness, 3 * blurred.sharpness);
  const cv::Mat full = cv::imdecode(large_image(0), cv::IMREAD_GRAYSCALE);
  EXPECT_NEAR(sharp.mean_level, cv::mean(full)[0], 1.0);
  EXPECT_EQ(capture::measure_shot(fakes::platter_image(0)).scale, 1) << "small images in full";
}

TEST(ShotCheck, OtherFormatsGoThroughOpenCv) {
  const cv::Mat image = cv::imdecode(fakes::platter_image(0), cv::IMREAD_GRAYSCALE);
  std::vector<uint8_t> png;
  cv::imencode(".png", image, png);
  const capture::ShotQuality quality = capture::measure_shot(png);
  ASSERT_TRUE(quality.decoded);
  EXPECT_EQ(quality.width, 200);
  EXPECT_NEAR(quality.sharpness, capture::measure_shot(fakes::platter_image(0)).sharpness, 1e-6);
  png.resize(png.size() / 2);
  EXPECT_FALSE(capture::measure_shot(png).decoded);
}

}  // namespace
