#include "evaluation/ground_truth_accuracy.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "cloud/ply.h"
#include "scanfolder/ground_truth_files.h"

namespace evaluation {
namespace fs = std::filesystem;

std::optional<ScanGroundTruth> read_scan_ground_truth(const fs::path& scan_root) {
  const fs::path mesh = scanfolder::object_mesh_path(scan_root);
  if (!fs::is_regular_file(mesh)) return std::nullopt;
  ScanGroundTruth truth;
  truth.poses = scanfolder::read_true_poses(scan_root);
  if (truth.poses.empty()) return std::nullopt;
  truth.mesh = cloud::read_ply_mesh(mesh);
  return truth;
}

GroundTruthFit fit_to_ground_truth(const colmap::Model& model, const ScanGroundTruth& truth) {
  std::vector<Eigen::Vector3d> estimated, reference;
  for (const auto& [id, image] : model.images) {
    const auto found = truth.poses.find(fs::path(image.name).stem().string());
    if (found == truth.poses.end()) continue;
    estimated.push_back(image.center());
    reference.push_back(found->second.center());
  }
  if (estimated.size() < 3) {
    throw std::runtime_error(fmt::format(
        "only {} registered images have a ground-truth camera: 3 are needed to align the cloud",
        estimated.size()));
  }
  GroundTruthFit fit;
  fit.alignment = geometry::align_points(estimated, reference);
  fit.cameras = static_cast<int>(estimated.size());
  double sum = 0;
  for (size_t i = 0; i < estimated.size(); ++i) {
    sum += (fit.alignment.apply(estimated[i]) - reference[i]).squaredNorm();
  }
  fit.camera_rms = std::sqrt(sum / static_cast<double>(estimated.size()));
  return fit;
}

GroundTruthReport measure_against_ground_truth(const fs::path& cloud_ply,
                                               const colmap::Model& model,
                                               const ScanGroundTruth& truth,
                                               const AccuracyOptions& options) {
  GroundTruthReport report;
  report.fit = fit_to_ground_truth(model, truth);
  std::vector<Eigen::Vector3f> points = cloud::read_ply_cloud(cloud_ply).points;
  for (Eigen::Vector3f& p : points) {
    p = report.fit.alignment.apply(p.cast<double>()).cast<float>();
  }
  report.accuracy = measure_accuracy(points, truth.mesh, options);
  return report;
}

void print_ground_truth(const GroundTruthReport& report, std::ostream& out) {
  out << fmt::format("{:<34}{} cameras, centres {:.4g} RMS after alignment\n", "ground truth frame",
                     report.fit.cameras, report.fit.camera_rms);
  print_accuracy(report.accuracy, out);
}

}  // namespace evaluation
