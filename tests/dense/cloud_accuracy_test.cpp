// report/cloud_accuracy.h, mesh_distance.h and ground_truth_cloud.h against known answers: an
// icosphere (convex, so a point moved off a face along its normal is exactly that far from the
// mesh), a half-covered sphere, and a scan folder whose reconstruction frame is a known
// similarity of the ground truth's.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "cloud/ply.h"
#include "evaluation/cloud_accuracy.h"
#include "evaluation/ground_truth_accuracy.h"
#include "evaluation/mesh_distance.h"
#include "pipeline/metrics_json.h"

namespace {
namespace fs = std::filesystem;
using evaluation::AccuracyOptions;
using evaluation::measure_accuracy;

// A unit icosahedron subdivided `levels` times, scaled to `radius`.
cloud::TriangleMesh icosphere(int levels, float radius) {
  const float g = (1 + std::sqrt(5.0f)) / 2;
  cloud::TriangleMesh mesh;
  mesh.vertices = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& v : mesh.vertices) v.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      return midpoints[key] = static_cast<int>(mesh.vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const Eigen::Vector3i& t : mesh.triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.insert(finer.end(), {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
    }
    mesh.triangles = finer;
  }
  for (auto& v : mesh.vertices) v *= radius;
  return mesh;
}

// Points on the mesh's faces (a random triangle, a uniform point in it) moved outwards along the
// face normal by `offset`: exactly `offset` from a convex mesh (edges and corners included).
std::vector<Eigen::Vector3f> offset_points(const cloud::TriangleMesh& mesh, size_t count,
                                           float offset, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(0, 1);
  std::uniform_int_distribution<size_t> triangle(0, mesh.triangles.size() - 1);
  std::vector<Eigen::Vector3f> points;
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector3i& t = mesh.triangles[triangle(random)];
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    float u = uniform(random), v = uniform(random);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3f normal = (b - a).cross(c - a).normalized();
    points.push_back(a + u * (b - a) + v * (c - a) + offset * normal);
  }
  return points;
}

TEST(PointTriangleDistance, InsideOnAnEdgeAndBeyondAVertex) {
  const Eigen::Vector3d a(0, 0, 0), b(4, 0, 0), c(0, 3, 0);
  EXPECT_NEAR(evaluation::point_triangle_distance({1, 1, 2}, a, b, c), 2, 1e-12);
  EXPECT_NEAR(evaluation::point_triangle_distance({2, -1, 0}, a, b, c), 1, 1e-12);  // below edge ab
  EXPECT_NEAR(evaluation::point_triangle_distance({-3, -4, 0}, a, b, c), 5, 1e-12);  // beyond a
  // Beyond the hypotenuse bc (normal (3, 4)/5 from its midpoint (2, 1.5)), 1 up.
  EXPECT_NEAR(evaluation::point_triangle_distance({2 + 0.6, 1.5 + 0.8, 1}, a, b, c), std::sqrt(2.0),
              1e-12);
  // A degenerate (line) triangle is its segment.
  EXPECT_NEAR(evaluation::point_triangle_distance({1, 2, 0}, a, b, b), 2, 1e-12);
}

TEST(MeshDistance, EqualsTheNearestOfAllTrianglesNearAndFar) {
  const cloud::TriangleMesh mesh = icosphere(2, 10);
  const evaluation::MeshDistance distance(mesh);
  std::mt19937 random(7);
  std::normal_distribution<float> normal(0, 1);
  std::uniform_real_distribution<float> radius(0, 25);
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3f p =
        Eigen::Vector3f(normal(random), normal(random), normal(random)).normalized() *
        radius(random);
    double brute = 1e30;
    for (const Eigen::Vector3i& t : mesh.triangles) {
      brute = std::min(brute,
                       evaluation::point_triangle_distance(
                           p.cast<double>(), mesh.vertices[t[0]].cast<double>(),
                           mesh.vertices[t[1]].cast<double>(), mesh.vertices[t[2]].cast<double>()));
    }
    ASSERT_NEAR(distance.distance(p), brute, 1e-9) << "point " << p.transpose();
  }
}

TEST(CloudAccuracy, PointsAtKnownOffsetsGiveTheirDistancesAndPrecision) {
  const cloud::TriangleMesh mesh = icosphere(3, 50);
  AccuracyOptions options;
  options.tau = 1;
  // 700 points 0.2 off, 200 at 0.6, 100 at 2: precision 0.9, median 0.2, p90 0.6, 0 far.
  std::vector<Eigen::Vector3f> points = offset_points(mesh, 700, 0.2f, 1);
  for (const auto& p : offset_points(mesh, 200, 0.6f, 2)) points.push_back(p);
  for (const auto& p : offset_points(mesh, 100, 2.0f, 3)) points.push_back(p);
  const evaluation::CloudAccuracy a = measure_accuracy(points, mesh, options);
  EXPECT_EQ(a.points, 1000u);
  EXPECT_NEAR(a.accuracy_mean, 0.7 * 0.2 + 0.2 * 0.6 + 0.1 * 2.0, 1e-4);
  EXPECT_NEAR(a.accuracy_median, 0.2, 1e-4);
  EXPECT_NEAR(a.accuracy_p90, 0.6, 1e-4);
  EXPECT_NEAR(a.precision, 0.9, 1e-9);
  EXPECT_EQ(a.far_points, 0u);
  EXPECT_DOUBLE_EQ(a.tau, 1);
  EXPECT_NEAR(a.diagonal, 100 * std::sqrt(3.0), 1);  // the icosphere's box is nearly the cube's

  // Ten points at 10 τ are the background left.
  for (const auto& p : offset_points(mesh, 10, 10.0f, 4)) points.push_back(p);
  const evaluation::CloudAccuracy with_far = measure_accuracy(points, mesh, options);
  EXPECT_EQ(with_far.far_points, 10u);
  EXPECT_NEAR(with_far.far_ratio, 10.0 / 1010, 1e-12);
}

TEST(CloudAccuracy, HalfCoveredSphereIsHalfComplete) {
  const cloud::TriangleMesh mesh = icosphere(4, 50);
  std::vector<Eigen::Vector3f> all = offset_points(mesh, 60000, 0.1f, 5), upper;
  for (const auto& p : all) {
    if (p.z() > 0) upper.push_back(p);
  }
  const evaluation::CloudAccuracy full = measure_accuracy(all, mesh);
  const evaluation::CloudAccuracy half = measure_accuracy(upper, mesh);
  EXPECT_GT(full.completeness, 0.99);
  EXPECT_NEAR(half.completeness, 0.5, 0.02);
  EXPECT_DOUBLE_EQ(half.recall, half.completeness);
  EXPECT_DOUBLE_EQ(half.precision, 1);
  EXPECT_NEAR(half.fscore, 2 * half.precision * half.recall / (half.precision + half.recall),
              1e-12);
  EXPECT_NEAR(half.tau, 0.01 * half.diagonal, 1e-12);  // τ defaults to 1 % of the diagonal
}

// Two concentric spheres 2 apart are 2 apart both ways; a far part in one of them (14 % of its
// area, beyond the 5 % a 95th percentile forgives) counts though the other direction sees nothing.
TEST(SymmetricHausdorff, IsTheLargerDirectionsQuantile) {
  const cloud::TriangleMesh inner = icosphere(4, 50), outer = icosphere(4, 52);
  EXPECT_NEAR(evaluation::symmetric_hausdorff(inner, outer, 0.95, 20000), 2, 0.1);
  cloud::TriangleMesh with_far_part = inner;
  const cloud::TriangleMesh part = icosphere(3, 20);
  const int base = static_cast<int>(with_far_part.vertices.size());
  for (const Eigen::Vector3f& v : part.vertices) {
    with_far_part.vertices.push_back(v + Eigen::Vector3f(200, 0, 0));
  }
  for (const Eigen::Vector3i& t : part.triangles) {
    with_far_part.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  EXPECT_GT(evaluation::symmetric_hausdorff(inner, with_far_part, 0.95, 20000), 100);
  EXPECT_GT(evaluation::symmetric_hausdorff(with_far_part, inner, 0.95, 20000), 100);
  EXPECT_LT(evaluation::symmetric_hausdorff(inner, with_far_part, 0.8, 20000), 1);
}

TEST(CloudAccuracy, BadInputsThrow) {
  const cloud::TriangleMesh mesh = icosphere(1, 1);
  EXPECT_THROW(measure_accuracy({}, mesh), std::invalid_argument);
  EXPECT_THROW(measure_accuracy({{0, 0, 0}}, cloud::TriangleMesh{}), std::invalid_argument);
  cloud::TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(measure_accuracy({{0, 0, 0}}, flat), std::invalid_argument);
}

// ASCII PLY with faces, as a ground-truth object.ply.
void write_mesh_ply(const cloud::TriangleMesh& mesh, const fs::path& path) {
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
      << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

TEST(GroundTruthCloud, AlignsTheModelFrameByCameraCentresAndMeasuresTheCloud) {
  const fs::path root = fs::path(::testing::TempDir()) / "ground_truth_cloud";
  fs::remove_all(root);
  EXPECT_FALSE(evaluation::read_scan_ground_truth(root).has_value());  // no groundtruth/: nothing
  fs::create_directories(root / "groundtruth" / "cameras");
  const cloud::TriangleMesh mesh = icosphere(3, 40);
  write_mesh_ply(mesh, root / "groundtruth" / "object.ply");

  // The model's frame: x_model = s R x_true + t, unknown to the code under test.
  const double scale = 0.01;
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(3, -1, 2);
  colmap::Model model;
  for (int i = 0; i < 12; ++i) {
    const double angle = 2 * M_PI * i / 12;
    const Eigen::Vector3d centre(400 * std::cos(angle), 400 * std::sin(angle), 150);
    const Eigen::Vector3d forward = -centre.normalized();
    const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Matrix3d r;  // platter to camera: rows are the camera axes
    r.row(0) = right;
    r.row(1) = forward.cross(right);
    r.row(2) = forward;
    const geometry::Pose truth = geometry::Pose::from_center(r, centre);
    char stem[8];
    std::snprintf(stem, sizeof stem, "%04d", i);
    std::ofstream(root / "groundtruth" / "cameras" / (std::string(stem) + ".json"))
        << nlohmann::json{{"format", 1},
                          {"R",
                           {{r(0, 0), r(0, 1), r(0, 2)},
                            {r(1, 0), r(1, 1), r(1, 2)},
                            {r(2, 0), r(2, 1), r(2, 2)}}},
                          {"t",
                           {truth.translation.x(), truth.translation.y(), truth.translation.z()}}}
               .dump();
    colmap::Image image;
    image.id = static_cast<uint32_t>(i + 1);
    image.name = std::string(stem) + ".jpg";
    const Eigen::Matrix3d model_rotation = r * turn.transpose();
    image.rotation = Eigen::Quaterniond(model_rotation);
    image.translation = -model_rotation * (scale * turn * centre + shift);
    model.images[image.id] = image;
  }
  cloud::PointCloud cloud;
  for (const auto& p : offset_points(mesh, 20000, 0.05f, 9)) {
    cloud.points.push_back((scale * turn * p.cast<double>() + shift).cast<float>());
  }
  cloud::write_ply(cloud, root / "cloud.ply");

  const auto truth = evaluation::read_scan_ground_truth(root);
  ASSERT_TRUE(truth.has_value());
  EXPECT_EQ(truth->poses.size(), 12u);
  EXPECT_EQ(truth->mesh.triangles.size(), mesh.triangles.size());
  const evaluation::GroundTruthReport judged =
      evaluation::measure_against_ground_truth(root / "cloud.ply", model, *truth);
  EXPECT_EQ(judged.fit.cameras, 12);
  EXPECT_LT(judged.fit.camera_rms, 1e-3);
  EXPECT_NEAR(judged.fit.alignment.scale, 1 / scale, 1e-6);
  EXPECT_NEAR(judged.accuracy.accuracy_mean, 0.05, 1e-3);
  EXPECT_DOUBLE_EQ(judged.accuracy.precision, 1);
  EXPECT_GT(judged.accuracy.fscore, 0.99);
  EXPECT_EQ(judged.accuracy.far_points, 0u);

  pipeline::write_metrics_json({{}, {}, {}, judged, {}}, root / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(root / "metrics.json"));
  for (const char* key :
       {"accuracy_mean", "accuracy_median", "accuracy_p90", "completeness", "precision", "recall",
        "fscore", "tau", "far_ratio", "far_points", "aligned_cameras", "camera_rms"}) {
    EXPECT_TRUE(metrics["ground_truth"].contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(metrics["ground_truth"]["fscore"].get<double>(), judged.accuracy.fscore);

  // Two cameras cannot fix the frame.
  colmap::Model two;
  two.images = {*model.images.begin(), *std::next(model.images.begin())};
  EXPECT_THROW(evaluation::fit_to_ground_truth(two, *truth), std::runtime_error);
}

}  // namespace
