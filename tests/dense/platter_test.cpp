// cloud/platter_removal.h: a noisy platter disc with its rim below and an object standing on it,
// tilted (the axis need not be a frame axis): the disc and rim go, the object stays, whether it is
// a ball or a box (whose top is a plane too); a cloud without a platter comes back whole. Cut by
// the turntable's geometry: the same with the expected top a few millimetres off, clutter beyond
// the platter's radius, a small object, a platter tilted 1° on its axis.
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
  // A ball of radius `r` standing on the platter: no plane of its own.
  void add_ball(float r = 30) {
    std::normal_distribution<float> gauss(0, 1);
    for (int i = 0; i < 8000; ++i) {
      const Eigen::Vector3f d =
          Eigen::Vector3f(gauss(random_), gauss(random_), gauss(random_)).normalized();
      add(Eigen::Vector3f(0, 0, r) + r * d, true);
    }
  }
  // A platter whose top is tilted by `tilt_deg` on the axis (a warped or badly seated one).
  void add_tilted_platter(float tilt_deg) {
    std::normal_distribution<float> noise(0, 0.3f);
    const float slope = std::tan(tilt_deg * static_cast<float>(M_PI) / 180);
    for (int i = 0; i < 10000; ++i) {
      const float r = 100 * std::sqrt(uniform()), a = angle();
      const float x = r * std::cos(a), y = r * std::sin(a);
      add({x, y, slope * x + noise(random_)}, false);
    }
  }
  // What the cameras see beyond the platter: the table below it and a backdrop up to 80 mm high.
  void add_surroundings() {
    for (int i = 0; i < 3000; ++i) {
      const float r = 110 + 60 * uniform(), a = angle();
      add({r * std::cos(a), r * std::sin(a), -20}, false);
      add({130 * std::cos(a), 130 * std::sin(a), 80 * uniform()}, false);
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

// The geometry of a platter at z = 0 of the scene, radius 100 mm, one cloud unit a millimetre,
// expected `off_mm` above where it is.
cloud::PlatterGeometry geometry_of(const Eigen::Matrix3f& turn, float off_mm) {
  cloud::PlatterGeometry g;
  g.up = turn * Eigen::Vector3f::UnitZ();
  g.centre = turn * Eigen::Vector3f(0, 0, off_mm);
  g.radius = 100;
  g.unit_mm = 1;
  return g;
}

// Every point kept is the object's; at least `recall` of the object is kept.
void expect_only_the_object(const Scene& scene, const cloud::PointCloud& kept, double recall) {
  size_t object = 0;
  for (const Eigen::Vector3f& p : kept.points) {
    const Eigen::Vector3f q = scene.turn_.transpose() * p;
    ASSERT_GT(q.z(), 0.5f) << "a platter or table point kept";
    ASSERT_LT(Eigen::Vector2f(q.x(), q.y()).norm(), 102.f) << "a point beyond the platter kept";
    ++object;
  }
  EXPECT_GE(object, static_cast<size_t>(recall * double(object_points(scene))));
}

TEST(PlatterAt, TheTurntablesGeometryFindsTheTopNearWhereItShouldBe) {
  for (const float off : {-6.f, 0.f, 4.f}) {
    Scene scene(kTilt);
    scene.add_platter();
    scene.add_ball();
    scene.add_surroundings();
    cloud::PlatterCut cut;
    cloud::CleanStep step;
    const cloud::PointCloud kept =
        cloud::remove_platter_at(scene.cloud, geometry_of(kTilt, off), {}, &cut, &step);
    expect_only_the_object(scene, kept, 0.97);
    EXPECT_TRUE(cut.refined) << step.detail;
    EXPECT_NEAR(cut.height, 0, 0.1) << step.detail;
    EXPECT_NEAR(cut.expected_height, off, 1e-4);
    EXPECT_GT(cut.outside, 2000u) << "the backdrop above the platter's height is cut by radius";
    EXPECT_EQ(step.after, kept.size());
    EXPECT_NE(step.detail.find("platter from the turntable"), std::string::npos) << step.detail;
  }
}

// The object's points above `margin` in the scene's frame: what a cut at the true top would keep.
size_t above_true_top(const Scene& scene, double margin) {
  size_t n = 0;
  for (size_t i = 0; i < scene.cloud.size(); ++i) {
    n += scene.is_object[i] && (scene.turn_.transpose() * scene.cloud.points[i]).z() > margin;
  }
  return n;
}

TEST(PlatterAt, ASmallObjectKeepsItsFootAsACutAtTheTrueTopWould) {
  Scene small(kTilt);
  small.add_platter();
  small.add_ball(5);  // a twentieth of the platter's diameter
  cloud::PlatterCut cut;
  const cloud::PointCloud kept =
      cloud::remove_platter_at(small.cloud, geometry_of(kTilt, 2), {}, &cut, nullptr);
  expect_only_the_object(small, kept, 0.85);
  const double oracle = double(above_true_top(small, cut.cut - cut.height));
  EXPECT_NEAR(double(kept.size()) / double(object_points(small)),
              oracle / double(object_points(small)), 0.01);
}

TEST(PlatterAt, APlatterTilted1DegreeOnItsAxisGoesToo) {
  Scene tilted(kTilt);
  tilted.add_tilted_platter(1);
  tilted.add_ball();
  const cloud::PointCloud kept =
      cloud::remove_platter_at(tilted.cloud, geometry_of(kTilt, 0), {}, nullptr, nullptr);
  const float slope = std::tan(static_cast<float>(M_PI) / 180);
  size_t disc = 0, object = 0;
  for (const Eigen::Vector3f& p : kept.points) {
    const Eigen::Vector3f q = kTilt.transpose() * p;
    (q.z() - slope * q.x() < 1.0f && q.z() < 2.0f ? disc : object)++;
  }
  EXPECT_LE(disc, 10u) << "at most 0.1 % of the disc's 10,000 points";
  EXPECT_GE(object, static_cast<size_t>(0.9 * double(object_points(tilted))));
}

// A platter 30 mm from where the geometry puts it (a profile that is not this machine's) is not
// searched for further, and nothing of the object is cut on the geometry's word.
TEST(PlatterAt, WithoutAPlaneNearTheExpectedTopNothingIsCut) {
  Scene ball(kTilt);
  ball.add_ball();
  cloud::PlatterCut cut;
  cloud::CleanStep step;
  EXPECT_EQ(cloud::remove_platter_at(ball.cloud, geometry_of(kTilt, 0), {}, &cut, &step).size(),
            ball.cloud.size());
  EXPECT_FALSE(cut.refined);
  EXPECT_NE(step.detail.find("no plane within 15 mm"), std::string::npos) << step.detail;
  Scene far(kTilt);
  far.add_platter();
  far.add_ball();
  EXPECT_EQ(cloud::remove_platter_at(far.cloud, geometry_of(kTilt, 30), {}, &cut, nullptr).size(),
            far.cloud.size());
  EXPECT_FALSE(cut.refined);
  cloud::PlatterGeometry none = geometry_of(kTilt, 0);
  none.unit_mm = 0;
  EXPECT_THROW(cloud::remove_platter_at(ball.cloud, none, {}, nullptr, nullptr),
               std::invalid_argument);
}

}  // namespace
