#include "evaluation/cloud_accuracy.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>
#include <ostream>
#include <random>
#include <stdexcept>

#include "cloud/neighbors.h"
#include "evaluation/mesh_distance.h"

namespace evaluation {

// A triangle by its area, then a uniform point in it.
std::vector<Eigen::Vector3f> sample_surface(const cloud::TriangleMesh& mesh, size_t count,
                                            uint32_t seed) {
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    total += 0.5 * (mesh.vertices[tri[1]].cast<double>() - a)
                       .cross(mesh.vertices[tri[2]].cast<double>() - a)
                       .norm();
    cumulative[t] = total;
  }
  if (!(total > 0)) throw std::invalid_argument("the mesh has no area");
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Eigen::Vector3f> samples(count);
  for (Eigen::Vector3f& sample : samples) {
    const size_t t = std::min<size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), uniform(random) * total) -
            cumulative.begin(),
        cumulative.size() - 1);
    const Eigen::Vector3i& tri = mesh.triangles[t];
    // Folding the unit square onto the triangle keeps the density uniform.
    double u = uniform(random), v = uniform(random);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3f& a = mesh.vertices[tri[0]];
    sample = a + static_cast<float>(u) * (mesh.vertices[tri[1]] - a) +
             static_cast<float>(v) * (mesh.vertices[tri[2]] - a);
  }
  return samples;
}

namespace {

double share_within(const std::vector<double>& distances, double limit) {
  const auto n =
      std::count_if(distances.begin(), distances.end(), [limit](double d) { return d <= limit; });
  return static_cast<double>(n) / static_cast<double>(distances.size());
}

double quantile(std::vector<double> values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// The quantile `q` of the distances from `from`'s samples to `to`'s surface.
double directed_quantile(const cloud::TriangleMesh& from, const cloud::TriangleMesh& to, double q,
                         size_t samples, uint32_t seed) {
  const std::vector<Eigen::Vector3f> points = sample_surface(from, samples, seed);
  const MeshDistance to_mesh(to);
  std::vector<double> distances(points.size());
  tbb::parallel_for(size_t{0}, points.size(),
                    [&](size_t i) { distances[i] = to_mesh.distance(points[i]); });
  return quantile(distances, q);
}

}  // namespace

double symmetric_hausdorff(const cloud::TriangleMesh& a, const cloud::TriangleMesh& b, double q,
                           size_t samples, uint32_t seed) {
  return std::max(directed_quantile(a, b, q, samples, seed),
                  directed_quantile(b, a, q, samples, seed));
}

CloudAccuracy measure_accuracy(const std::vector<Eigen::Vector3f>& points,
                               const cloud::TriangleMesh& mesh, const AccuracyOptions& options) {
  if (points.empty()) throw std::invalid_argument("the cloud is empty");
  if (mesh.triangles.empty()) throw std::invalid_argument("the mesh has no triangles");
  CloudAccuracy result;
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& v : mesh.vertices) box.extend(v);
  result.diagonal = box.diagonal().norm();
  result.tau = options.tau > 0 ? options.tau : options.tau_ratio * result.diagonal;
  if (!(result.tau > 0)) throw std::invalid_argument("τ must be positive");
  result.points = points.size();
  result.mesh_samples = options.mesh_samples;
  result.far_factor = options.far_factor;

  const MeshDistance to_mesh(mesh);
  std::vector<double> accuracy(points.size());
  tbb::parallel_for(size_t{0}, points.size(),
                    [&](size_t i) { accuracy[i] = to_mesh.distance(points[i]); });

  const std::vector<Eigen::Vector3f> samples =
      sample_surface(mesh, options.mesh_samples, options.seed);
  const cloud::NeighborIndex to_cloud(points);
  std::vector<double> completeness(samples.size());
  tbb::parallel_for(size_t{0}, samples.size(), [&](size_t i) {
    std::vector<uint32_t> index;
    std::vector<float> squared;
    to_cloud.knn(samples[i], 1, index, squared);
    completeness[i] = std::sqrt(static_cast<double>(squared[0]));
  });

  result.accuracy_mean =
      std::accumulate(accuracy.begin(), accuracy.end(), 0.0) / static_cast<double>(points.size());
  result.accuracy_median = quantile(accuracy, 0.5);
  result.accuracy_p90 = quantile(accuracy, 0.9);
  result.precision = share_within(accuracy, result.tau);
  result.completeness = result.recall = share_within(completeness, result.tau);
  const double sum = result.precision + result.recall;
  result.fscore = sum > 0 ? 2 * result.precision * result.recall / sum : 0;
  const double far = options.far_factor * result.tau;
  result.far_points = static_cast<size_t>(
      std::count_if(accuracy.begin(), accuracy.end(), [far](double d) { return d > far; }));
  result.far_ratio = static_cast<double>(result.far_points) / static_cast<double>(points.size());
  return result;
}

nlohmann::json to_json(const CloudAccuracy& a) {
  return {{"points", a.points},
          {"mesh_samples", a.mesh_samples},
          {"diagonal", a.diagonal},
          {"tau", a.tau},
          {"accuracy_mean", a.accuracy_mean},
          {"accuracy_median", a.accuracy_median},
          {"accuracy_p90", a.accuracy_p90},
          {"completeness", a.completeness},
          {"precision", a.precision},
          {"recall", a.recall},
          {"fscore", a.fscore},
          {"far_factor", a.far_factor},
          {"far_points", a.far_points},
          {"far_ratio", a.far_ratio}};
}

void print_accuracy(const CloudAccuracy& a, std::ostream& out) {
  out << fmt::format("{:<34}{:.4g} (1 % of diagonal {:.4g} is {:.4g})\n", "tau", a.tau, a.diagonal,
                     0.01 * a.diagonal);
  out << fmt::format("{:<34}{:.4g} mean, {:.4g} median, {:.4g} p90\n", "accuracy (cloud to mesh)",
                     a.accuracy_mean, a.accuracy_median, a.accuracy_p90);
  out << fmt::format("{:<34}{:.3f}\n", "completeness (mesh within tau)", a.completeness);
  out << fmt::format("{:<34}{:.3f} precision, {:.3f} recall, {:.3f} F-score\n", "at tau",
                     a.precision, a.recall, a.fscore);
  out << fmt::format("{:<34}{} points ({:.2f} %) beyond {:g} tau\n", "background left",
                     a.far_points, 100 * a.far_ratio, a.far_factor);
}

}  // namespace evaluation
