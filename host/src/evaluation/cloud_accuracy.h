// How close a reconstructed cloud is to a ground-truth mesh, as multi-view stereo benchmarks
// report it (Tanks and Temples, DTU): accuracy is the cloud-to-mesh distance (exact point to
// triangle), completeness the share of area-uniform mesh samples within τ of the cloud; precision
// and recall at τ and their harmonic mean, the F-score. Both must already share one frame.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "cloud/point_cloud.h"

namespace evaluation {

struct AccuracyOptions {
  double tau = 0;  // mesh units; 0: tau_ratio of the mesh's bounding-box diagonal
  double tau_ratio = 0.01;
  size_t mesh_samples = 100000;  // area-uniform samples for completeness
  double far_factor = 5;         // points beyond far_factor * τ are counted as left background
  uint32_t seed = 1;             // of the mesh samples: the same inputs give the same figures
};

struct CloudAccuracy {
  size_t points = 0;
  size_t mesh_samples = 0;
  double diagonal = 0;  // of the mesh's bounding box
  double tau = 0;
  double accuracy_mean = 0, accuracy_median = 0, accuracy_p90 = 0;  // cloud -> mesh
  double precision = 0;     // share of cloud points within τ of the mesh
  double completeness = 0;  // share of mesh samples within τ of the cloud (= recall)
  double recall = 0;
  double fscore = 0;
  double far_factor = 0;
  size_t far_points = 0;  // farther than far_factor * τ from the mesh: background left
  double far_ratio = 0;
};

// `count` points uniform over the mesh's area, the same for the same seed. Throws
// std::invalid_argument for a mesh without area.
std::vector<Eigen::Vector3f> sample_surface(const cloud::TriangleMesh& mesh, size_t count,
                                            uint32_t seed);

// Measures `points` against `mesh`. Throws std::invalid_argument for an empty cloud, a mesh
// without triangles or area, or a non-positive τ.
CloudAccuracy measure_accuracy(const std::vector<Eigen::Vector3f>& points,
                               const cloud::TriangleMesh& mesh,
                               const AccuracyOptions& options = {});

// The symmetric Hausdorff distance at quantile `q` (0.95: its 95th percentile) between two
// meshes in one frame: `samples` area-uniform points of each measured exactly to the other's
// surface, the larger of the two quantiles. Throws std::invalid_argument as sample_surface.
double symmetric_hausdorff(const cloud::TriangleMesh& a, const cloud::TriangleMesh& b, double q,
                           size_t samples = 100000, uint32_t seed = 1);

nlohmann::json to_json(const CloudAccuracy& accuracy);
void print_accuracy(const CloudAccuracy& accuracy, std::ostream& out);

}  // namespace evaluation
