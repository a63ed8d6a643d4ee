// Exposures: the platter's true angle at the moment of exposure (latency), motion blur that
// grows with the platter's speed, the object mask, noise, and features for SfM.
#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>

#include "sim/render_exposure.h"
#include "sim/scene_motion.h"
#include "simcam_scene.h"

namespace {

// A platter on a scripted time line: constant speed, time standing at `now` (no waiting).
class ScriptedPlatter : public sim::PlatterClock {
 public:
  ScriptedPlatter(double angle0, double speed, double now) : a0_(angle0), w_(speed), now_(now) {}
  double now_s() const override { return now_; }
  double true_angle_deg(double t) const override { return a0_ + w_ * t; }

 private:
  double a0_, w_, now_;
};

// Mean squared Laplacian inside the mask: high for a sharp image, falling as blur grows.
double sharpness(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat grey, lap;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Laplacian(grey, lap, CV_32F);
  cv::Mat inner;
  cv::erode(mask, inner, cv::Mat(), cv::Point(-1, -1), 4);
  const cv::Scalar m = cv::mean(lap.mul(lap), inner);
  return m[0];
}

sim::ExposureSettings settings(double exposure_s, double noise = 0) {
  sim::ExposureSettings s;
  s.latency_s = 0.05;
  s.exposure_s = exposure_s;
  s.noise_sigma = noise;
  return s;
}

TEST(Exposure, MotionBlurGrowsWithThePlattersSpeed) {
  // Blur: how far the exposure strays from a still render at its mid-exposure angle.
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kVase);
  const sim::PinholeCamera cam = simcam_test::test_camera(320, 240);
  std::vector<double> blur, sharp;
  std::vector<int> samples;
  for (double speed : {0.0, 30.0, 90.0, 270.0}) {
    const ScriptedPlatter platter(0, speed, 10);
    const sim::Frame f = sim::expose(scene, cam, platter, 1.0, settings(1.0 / 30), 1);
    cv::Mat still;
    sim::render(scene, cam, f.exposure.angle_mid_deg).colour.convertTo(still, CV_8UC3);
    blur.push_back(cv::mean(cv::abs(f.image - still) + cv::abs(still - f.image), f.object_mask)[1]);
    sharp.push_back(sharpness(f.image, f.object_mask));
    samples.push_back(f.exposure.samples);
  }
  std::cout << "blur at 0, 30, 90, 270 deg/s: " << blur[0] << " " << blur[1] << " " << blur[2]
            << " " << blur[3] << "\n";
  EXPECT_EQ(samples[0], 1) << "a still platter needs one sub-frame";
  EXPECT_LT(blur[0], 0.5) << "a still platter gives a sharp image";
  for (size_t i = 1; i < blur.size(); ++i) {
    EXPECT_GT(blur[i], blur[i - 1] * 1.5 + 0.2) << "speed step " << i;
    EXPECT_GT(samples[i], samples[i - 1]);
  }
  EXPECT_LT(sharp.back(), sharp.front() * 0.7) << "fast motion smears the texture";
}

TEST(Exposure, CapturesThePlattersTrueAngleAfterTheLatency) {
  // Triggered at t = 2 s on a platter turning 30°/s: the exposure opens 50 ms later.
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kBox);
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const ScriptedPlatter platter(10, 30, 5);
  sim::ExposureSettings s = settings(1.0 / 500);
  s.max_blur_samples = 1;
  const sim::Frame f = sim::expose(scene, cam, platter, 2.0, s, 1);
  EXPECT_NEAR(f.exposure.start_s, 2.05, 1e-9);
  EXPECT_NEAR(f.exposure.angle_mid_deg, 10 + 30 * (2.05 + 0.001), 1e-6);
  // The picture matches a render at that angle, and not one at the trigger's angle.
  cv::Mat at_exposure, at_trigger;
  sim::render(scene, cam, f.exposure.angle_mid_deg).colour.convertTo(at_exposure, CV_8UC3);
  sim::render(scene, cam, 10 + 30 * 2.0).colour.convertTo(at_trigger, CV_8UC3);
  EXPECT_LT(cv::norm(f.image, at_exposure, cv::NORM_L1),
            cv::norm(f.image, at_trigger, cv::NORM_L1) / 3);
}

TEST(Exposure, MaskIsTheObjectsPixels) {
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kVase);
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const ScriptedPlatter still(45, 0, 10);
  const sim::Frame f = sim::expose(scene, cam, still, 1.0, settings(1.0 / 60, 2), 3);
  const cv::Mat labels = sim::render(scene, cam, 45).labels == uint8_t(sim::Part::kObject);
  EXPECT_EQ(cv::countNonZero(f.object_mask != labels), 0);
  EXPECT_GT(cv::countNonZero(f.object_mask), 640 * 480 / 20);
}

TEST(Exposure, NoiseHasTheSetSigmaAndTheSeedRepeatsIt) {
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kBox);
  const sim::PinholeCamera cam = simcam_test::test_camera(320, 240);
  const ScriptedPlatter still(0, 0, 10);
  const sim::Frame clean = sim::expose(scene, cam, still, 1.0, settings(0.01, 0), 1);
  const sim::Frame a = sim::expose(scene, cam, still, 1.0, settings(0.01, 4), 7);
  const sim::Frame b = sim::expose(scene, cam, still, 1.0, settings(0.01, 4), 7);
  const sim::Frame c = sim::expose(scene, cam, still, 1.0, settings(0.01, 4), 8);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_INF), 0);
  cv::Mat diff;
  cv::subtract(a.image, clean.image, diff, cv::noArray(), CV_32FC3);
  cv::Scalar mean, dev;
  cv::meanStdDev(diff.reshape(1), mean, dev);
  EXPECT_NEAR(dev[0], 4, 0.5);
}

int sift_features(sim::ObjectKind kind) {
  const sim::Scene& scene = simcam_test::scene_with(kind);
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const ScriptedPlatter still(0, 0, 10);
  const sim::Frame f = sim::expose(scene, cam, still, 1.0, settings(0.01, 2), 1);
  cv::Mat inner;
  cv::erode(f.object_mask, inner, cv::Mat(), cv::Point(-1, -1), 3);
  std::vector<cv::KeyPoint> keys;
  cv::SIFT::create()->detect(f.image, keys, inner);
  return static_cast<int>(keys.size());
}

TEST(Exposure, TexturedObjectsGiveSiftFeaturesAndThePlainOneAlmostNone) {
  const int vase = sift_features(sim::ObjectKind::kVase);
  const int box = sift_features(sim::ObjectKind::kBox);
  const int plain = sift_features(sim::ObjectKind::kPlain);
  // 140 on the vase since textures are filtered to the pixel footprint (sim/render_texture.h):
  // the point-sampled textures also gave features on aliasing patterns.
  EXPECT_GT(vase, 120);
  std::cout << "SIFT features: vase " << vase << ", box " << box << ", plain " << plain << "\n";
  EXPECT_GT(box, 60);
  EXPECT_LT(plain * 5, std::min(vase, box));
}

TEST(Exposure, JpegDecodesToTheImage) {
  const cv::Mat img(48, 64, CV_8UC3, cv::Scalar(40, 120, 200));
  const std::vector<uint8_t> jpeg = sim::encode_jpeg(img, 95);
  ASSERT_GT(jpeg.size(), 4u);
  EXPECT_EQ(jpeg[0], 0xFF);
  EXPECT_EQ(jpeg[1], 0xD8);
  const cv::Mat back = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_LT(cv::norm(back, img, cv::NORM_INF), 4);
}

}  // namespace
