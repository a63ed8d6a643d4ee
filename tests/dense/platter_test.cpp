// cloud/platter.h: a noisy platter disc with its rim below and an object standing on it, tilted
// (the axis need not be a frame axis): the disc and rim go, the object stays, whether it is a
// ball or a box (whose top is a plane too); a cloud without a platter comes back whole.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "cloud/platter_removal.h"

namespace {

class Scene {
 public:
  explicit Scene(const Eigen::Matrix3f& turn) : turn_(turn) {}

  // Platter top at z = 0 (radius 100, noise 0.3), its rim z in [-12, 0].
  void add_platter() {
    std::normal_distribution<float> noise(0, 0.3f);
    for (int i = 0; i < 10000; ++i) {
      const float r = 100 * std::sqrt(uniform()), a = angle();
      add({r * std::cos(a), r * std::sin(a), noise(random_)}, false);
    }
    for (int i = 0; i < 3000; ++i) {
      const float a = angle();
      add({100 * std::cos(a), 100 * std::sin(a), -12 * uniform()}, false);
    }
  }
  // A ball of radius 30 standing on the platter: no plane of its own.
  void add_ball() {
    std::normal_distribution<float> gauss(0, 1);
    for (int i = 0; i < 8000; ++i) {
      const Eigen::Vector3f d =
          Eigen::Vector3f(gauss(random_), gauss(random_), gauss(random_)).normalized();
      add(Eigen::Vector3f(0, 0, 30) + 30 * d, true);
    }
  }
  // The four sides and the top of a 60 mm cube standing on the platter: its top is a plane.
  void add_box() {
    for (int face = 0; face < 5; ++face) {
      for (int i = 0; i < 2000; ++i) {
        const float u = 60 * uniform() - 30, v = 60 * uniform();
        const Eigen::Vector3f sides[] = {
            {u, -30, v}, {u, 30, v}, {-30, u, v}, {30, u, v}, {u, v - 30, 60}};
        add(sides[face], true);
      }
    }
  }

  cloud::PointCloud cloud;
  std::vector<bool> is_object;  // per point
  const Eigen::Matrix3f turn_;

 private:
  float uniform() { return std::uniform_real_distribution<float>(0, 1)(random_); }
  float angle() { return 2 * static_cast<float>(M_PI) * uniform(); }
  void add(const Eigen::Vector3f& p, bool object) {
    cloud.points.push_back(turn_ * p);
    is_object.push_back(object);
  }
  std::mt19937 random_{3};
};

size_t object_points(const Scene& scene) {
  size_t n = 0;
  for (bool b : scene.is_object) n += b;
  return n;
}

const Eigen::Matrix3f kTilt =
    Eigen::AngleAxisf(0.4f, Eigen::Vector3f(1, -2, 0.5f).normalized()).toRotationMatrix();

TEST(Platter, TheDiscAndItsRimGoTheObjectStays) {
  for (const bool box : {false, true}) {
    Scene scene(kTilt);
    scene.add_platter();
    box ? scene.add_box() : scene.add_ball();
    cloud::CleanStep step;
    const cloud::PointCloud kept =
        cloud::remove_platter(scene.cloud, 2 * (kTilt * Eigen::Vector3f::UnitZ()), {}, &step);
    // What is left is the object above the cut: nothing of the disc (|z| <~ 1) or the rim.
    for (const Eigen::Vector3f& p : kept.points) {
      ASSERT_GT((kTilt.transpose() * p).z(), 0.5f) << (box ? "box" : "ball");
    }
    EXPECT_GE(kept.size(), static_cast<size_t>(0.97 * double(object_points(scene)))) << box;
    EXPECT_LE(kept.size(), object_points(scene));
    EXPECT_EQ(step.name, "platter");
    EXPECT_EQ(step.before, scene.cloud.size());
    EXPECT_EQ(step.after, kept.size());
    EXPECT_NE(step.detail.find("cut at"), std::string::npos) << step.detail;
  }
}

TEST(Platter, ACloudWithoutAPlatterComesBackWhole) {
  Scene ball(Eigen::Matrix3f::Identity());
  ball.add_ball();
  cloud::CleanStep step;
  EXPECT_EQ(cloud::remove_platter(ball.cloud, Eigen::Vector3f::UnitZ(), {}, &step).size(),
            ball.cloud.size());
  EXPECT_EQ(step.detail, "no plane across the axis");

  // A box's top is a plane across the axis, but nothing stands on it; upside down, what stands
  // on it is no narrower.
  Scene box(kTilt);
  box.add_box();
  EXPECT_EQ(cloud::remove_platter(box.cloud, kTilt * Eigen::Vector3f::UnitZ(), {}, &step).size(),
            box.cloud.size());
  EXPECT_NE(step.detail.find("nothing above"), std::string::npos) << step.detail;
  EXPECT_EQ(cloud::remove_platter(box.cloud, -(kTilt * Eigen::Vector3f::UnitZ()), {}, &step).size(),
            box.cloud.size());
  EXPECT_NE(step.detail.find("no wider"), std::string::npos) << step.detail;

  EXPECT_THROW(cloud::remove_platter(ball.cloud, Eigen::Vector3f::Zero(), {}, nullptr),
               std::invalid_argument);
}

}  // namespace
