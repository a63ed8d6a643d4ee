#include "sim/scene_texture.h"

#include <opencv2/imgproc.hpp>

#include <string>

namespace sim {
namespace {

cv::Scalar random_colour(cv::RNG& rng, int lo = 0, int hi = 256) {
  return cv::Scalar(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi));
}

// Smooth colour variation: a coarse random grid enlarged with bicubic interpolation.
cv::Mat smooth_noise(cv::RNG& rng, int size, int cells, int lo, int hi) {
  cv::Mat coarse(cells, cells, CV_8UC3);
  rng.fill(coarse, cv::RNG::UNIFORM, cv::Scalar::all(lo), cv::Scalar::all(hi));
  cv::Mat out;
  cv::resize(coarse, out, cv::Size(size, size), 0, 0, cv::INTER_CUBIC);
  return out;
}

// Fine grain, then a blur that keeps every detail at least a few texels wide.
void finish(cv::Mat& texture, cv::RNG& rng, double grain, double blur_sigma) {
  cv::Mat noise(texture.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(grain));
  cv::Mat sum;
  cv::add(texture, noise, sum, cv::noArray(), CV_16SC3);
  sum.convertTo(texture, CV_8UC3);
  cv::GaussianBlur(texture, texture, cv::Size(), blur_sigma);
}

cv::Point random_point(cv::RNG& rng, int size) {
  return cv::Point(rng.uniform(0, size), rng.uniform(0, size));
}

void draw_speckled(cv::Mat& t, cv::RNG& rng) {
  const int n = t.rows;
  t = smooth_noise(rng, n, 6, 40, 230);
  for (int i = 0; i < n * n / 700; ++i) {
    cv::circle(t, random_point(rng, n), rng.uniform(3, 26), random_colour(rng), cv::FILLED,
               cv::LINE_AA);
  }
  for (int i = 0; i < n * n / 5000; ++i) {
    const cv::Size axes(rng.uniform(6, 40), rng.uniform(3, 14));
    cv::ellipse(t, random_point(rng, n), axes, rng.uniform(0, 180), 0, 360, random_colour(rng),
                cv::FILLED, cv::LINE_AA);
  }
  for (int i = 0; i < n * n / 5000; ++i) {
    const cv::Point a = random_point(rng, n);
    const cv::Point b = a + cv::Point(rng.uniform(-60, 61), rng.uniform(-60, 61));
    cv::line(t, a, b, random_colour(rng), rng.uniform(2, 5), cv::LINE_AA);
  }
  finish(t, rng, 6, 1.2);
}

void draw_rubber_mat(cv::Mat& t, cv::RNG& rng) {
  const int n = t.rows;
  t = smooth_noise(rng, n, 4, 35, 70);
  for (int i = 0; i < n * n / 1200; ++i) {
    cv::circle(t, random_point(rng, n), rng.uniform(3, 11), random_colour(rng, 120, 256),
               cv::FILLED, cv::LINE_AA);
  }
  for (int i = 0; i < n * n / 12000; ++i) {
    cv::circle(t, random_point(rng, n), rng.uniform(12, 40), random_colour(rng, 90, 256), 3,
               cv::LINE_AA);
  }
  finish(t, rng, 5, 1.2);
}

void draw_posters(cv::Mat& t, cv::RNG& rng) {
  const int n = t.rows;
  t = smooth_noise(rng, n, 5, 150, 215);
  for (int i = 0; i < n * n / 20000; ++i) {
    const cv::Point a = random_point(rng, n);
    const cv::Point b = a + cv::Point(rng.uniform(40, 260), rng.uniform(40, 260));
    cv::rectangle(t, a, b, random_colour(rng), cv::FILLED);
    std::string word;
    for (int k = rng.uniform(3, 9); k > 0; --k) word += static_cast<char>('A' + rng.uniform(0, 26));
    cv::putText(t, word, a + cv::Point(6, 34), cv::FONT_HERSHEY_DUPLEX, rng.uniform(0.8, 1.6),
                random_colour(rng), 2, cv::LINE_AA);
  }
  for (int i = 0; i < n * n / 4000; ++i) {
    cv::circle(t, random_point(rng, n), rng.uniform(4, 20), random_colour(rng), cv::FILLED,
               cv::LINE_AA);
  }
  finish(t, rng, 4, 1.3);
}

// Random, not repeating: a mat of letters or a grid would give the mapper look-alike features.
void draw_feature_mat(cv::Mat& t, cv::RNG& rng) {
  const int n = t.rows;
  t = smooth_noise(rng, n, 3, 225, 245);
  for (int i = 0; i < n * n / 600; ++i) {
    cv::circle(t, random_point(rng, n), rng.uniform(2, 14), random_colour(rng, 0, 120), cv::FILLED,
               cv::LINE_AA);
  }
  for (int i = 0; i < n * n / 6000; ++i) {
    const cv::Point a = random_point(rng, n);
    const cv::Point b = a + cv::Point(rng.uniform(-40, 41), rng.uniform(-40, 41));
    cv::line(t, a, b, random_colour(rng, 0, 160), rng.uniform(2, 6), cv::LINE_AA);
  }
  finish(t, rng, 4, 1.2);
}

void draw_wood(cv::Mat& t, cv::RNG& rng) {
  const int n = t.rows;
  // Streaks: noise stretched 32 times along x.
  cv::Mat coarse(n / 4, n / 128, CV_8UC1);
  rng.fill(coarse, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::Mat streaks;
  cv::resize(coarse, streaks, cv::Size(n, n), 0, 0, cv::INTER_CUBIC);
  const cv::Vec3f dark(30, 60, 105), light(90, 150, 200);
  t.create(n, n, CV_8UC3);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const float s = streaks.at<uint8_t>(y, x) / 255.0f;
      t.at<cv::Vec3b>(y, x) = cv::Vec3b(dark * (1 - s) + light * s);
    }
  }
  for (int i = 0; i < n * n / 40000; ++i) {
    const cv::Size axes(rng.uniform(10, 40), rng.uniform(4, 12));
    cv::ellipse(t, random_point(rng, n), axes, rng.uniform(-10, 10), 0, 360, cv::Scalar(20, 40, 70),
                3, cv::LINE_AA);
  }
  finish(t, rng, 5, 1.2);
}

}  // namespace

cv::Mat make_texture(TextureStyle style, uint32_t seed, int size) {
  cv::RNG rng(0x9E3779B97F4A7C15ull ^ (uint64_t{seed} * 1000003u + static_cast<int>(style)));
  cv::Mat t(size, size, CV_8UC3);
  switch (style) {
    case TextureStyle::kSpeckled:
      draw_speckled(t, rng);
      break;
    case TextureStyle::kRubberMat:
      draw_rubber_mat(t, rng);
      break;
    case TextureStyle::kPosters:
      draw_posters(t, rng);
      break;
    case TextureStyle::kFeatureMat:
      draw_feature_mat(t, rng);
      break;
    case TextureStyle::kWood:
      draw_wood(t, rng);
      break;
    case TextureStyle::kMatte:
      t = smooth_noise(rng, size, 3, 186, 192);
      break;
    case TextureStyle::kFlatWhite:
      t.setTo(cv::Scalar::all(255));
      break;
  }
  return t;
}

}  // namespace sim
