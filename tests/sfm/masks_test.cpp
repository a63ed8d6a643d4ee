// Object masks on synthetic turntable images: a still, textured background and an object that
// moves from shot to shot; the mask must keep the object and drop the background.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

#include "sfm/masks.h"
#include "test_support.h"

namespace {

constexpr int kWidth = 320, kHeight = 240, kShots = 9;

cv::Mat textured_background() {
  cv::Mat background(kHeight, kWidth, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(background, cv::RNG::UNIFORM, cv::Scalar::all(60), cv::Scalar::all(200));
  cv::GaussianBlur(background, background, cv::Size(3, 3), 0);
  return background;
}

// The object's true silhouette in shot i: a disc that travels across the frame.
cv::Mat object_silhouette(int i) {
  cv::Mat mask = cv::Mat::zeros(kHeight, kWidth, CV_8U);
  cv::circle(mask, cv::Point(60 + 25 * i, 120), 35, 255, cv::FILLED);
  return mask;
}

cv::Mat shot(const cv::Mat& background, int i) {
  cv::Mat image = background.clone();
  cv::Mat object(kHeight, kWidth, CV_8UC3);
  cv::RNG rng(100 + i);
  rng.fill(object, cv::RNG::UNIFORM, cv::Scalar(0, 0, 120), cv::Scalar(80, 80, 255));
  object.copyTo(image, object_silhouette(i));
  return image;
}

double intersection_over_union(const cv::Mat& a, const cv::Mat& b) {
  return cv::countNonZero(a & b) / static_cast<double>(cv::countNonZero(a | b));
}

TEST(Masks, TemporalMedianIsTheBackground) {
  const cv::Mat background = textured_background();
  std::vector<cv::Mat> images;
  for (int i = 0; i < kShots; ++i) images.push_back(shot(background, i));
  const cv::Mat median = sfm::temporal_median(images);
  cv::Mat difference;
  cv::absdiff(median, background, difference);
  EXPECT_EQ(cv::countNonZero(difference.reshape(1) > 0), 0);
  EXPECT_THROW(sfm::temporal_median({images[0], cv::Mat(10, 10, CV_8UC3)}), std::invalid_argument);
}

TEST(Masks, WrittenMasksKeepTheObjectAndDropTheBackground) {
  sfm_test::TempDir dir("sfm-masks");
  const cv::Mat background = textured_background();
  std::vector<std::string> names;
  for (int i = 0; i < kShots; ++i) {
    names.push_back("images/" + std::to_string(1000 + i) + ".png");
    std::filesystem::create_directories(dir.path() / "images");
    ASSERT_TRUE(cv::imwrite((dir.path() / names.back()).string(), shot(background, i)));
  }
  sfm::MaskOptions options;
  options.grow_fraction = 0;
  const sfm::MaskSummary summary = sfm::write_masks(
      dir.path(), names, std::nullopt, dir.path() / "masks", options, dir.path() / "mvs-masks");
  EXPECT_NE(summary.background_source.find("temporal median of 9"), std::string::npos);
  EXPECT_TRUE(summary.untrusted.empty());
  for (int i = 0; i < kShots; ++i) {
    // COLMAP's naming: the image's relative name with ".png" appended.
    const cv::Mat mask =
        cv::imread((dir.path() / "masks" / (names[i] + ".png")).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(mask.empty()) << names[i];
    EXPECT_GT(intersection_over_union(mask, object_silhouette(i)), 0.9) << names[i];
    const cv::Mat dense =
        cv::imread((dir.path() / "mvs-masks" / (names[i] + ".png")).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(dense.size(), mask.size()) << names[i];
    EXPECT_GT(intersection_over_union(dense, object_silhouette(i)), 0.9) << names[i];
  }
  const double object_share = cv::countNonZero(object_silhouette(0)) / double(kWidth * kHeight);
  EXPECT_NEAR(summary.mean_kept_fraction, object_share, 0.03);
}

TEST(Masks, EmptyPlatterPhotoIsUsedWhenGiven) {
  sfm_test::TempDir dir("sfm-masks-background");
  const cv::Mat background = textured_background();
  // Two shots only: too few for a median, enough with the empty platter.
  std::vector<std::string> names = {"a.png", "b.png"};
  for (int i = 0; i < 2; ++i) cv::imwrite((dir.path() / names[i]).string(), shot(background, i));
  cv::imwrite((dir.path() / "background.png").string(), background);
  sfm::MaskOptions options;
  options.grow_fraction = 0;
  const sfm::MaskSummary summary = sfm::write_masks(
      dir.path(), names, dir.path() / "background.png", dir.path() / "masks", options);
  EXPECT_NE(summary.background_source.find("background photo"), std::string::npos);
  const cv::Mat mask = cv::imread((dir.path() / "masks/b.png.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(mask.empty());
  EXPECT_GT(intersection_over_union(mask, object_silhouette(1)), 0.9);
}

// A ring-shaped object: the SfM mask fills its hole, where the still background shows; the dense
// stage's mask leaves the hole out and keeps the ring, also the specks of the ring's texture that
// happen to match the background.
TEST(Masks, DenseMasksLeaveOutTheStillBackgroundInsideTheObject) {
  const cv::Mat background = textured_background();
  cv::Mat ring = cv::Mat::zeros(kHeight, kWidth, CV_8U), hole = ring.clone();
  cv::circle(ring, cv::Point(160, 120), 60, 255, cv::FILLED);
  cv::circle(hole, cv::Point(160, 120), 25, 255, cv::FILLED);
  ring &= ~hole;
  cv::Mat image = background.clone();
  cv::Mat object(kHeight, kWidth, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(object, cv::RNG::UNIFORM, cv::Scalar(0, 0, 120), cv::Scalar(80, 80, 255));
  for (int k = 0; k < 20; ++k) {  // a few 2x2 specks coloured as the background behind them
    const cv::Rect speck(120 + 4 * k, 80, 2, 2);
    background(speck).copyTo(object(speck));
  }
  object.copyTo(image, ring);
  const sfm::MaskOptions options;
  const cv::Mat sfm_mask = sfm::object_mask(image, background, options);
  EXPECT_GT(cv::countNonZero(sfm_mask & hole), 0.95 * cv::countNonZero(hole)) << "filled";
  const cv::Mat dense = sfm::without_still_background(sfm_mask, image, background, options);
  EXPECT_LT(cv::countNonZero(dense & hole), 0.05 * cv::countNonZero(hole));
  EXPECT_GT(intersection_over_union(dense, ring), 0.95);
  EXPECT_EQ(cv::countNonZero(dense & ~sfm_mask), 0) << "never beyond the SfM mask";
  EXPECT_EQ(cv::countNonZero(dense(cv::Rect(120, 80, 80, 2))), 160) << "the specks are kept";
}

TEST(Masks, ImageThatCannotBeDecodedIsNamed) {
  sfm_test::TempDir dir("sfm-masks-bad");
  std::ofstream(dir.path() / "broken.jpg") << "not a jpeg";
  try {
    sfm::write_masks(dir.path(), {"broken.jpg"}, std::nullopt, dir.path() / "masks", {});
    FAIL() << "a broken image was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.jpg"), std::string::npos);
  }
}

}  // namespace
