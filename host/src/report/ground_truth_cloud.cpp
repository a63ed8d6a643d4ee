#include "report/ground_truth_cloud.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "cloud/ply.h"

namespace report {
namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!in.is_open() || j.is_discarded() || !j.is_object()) {
    throw std::runtime_error(path.string() + ": not a JSON object");
  }
  return j;
}

// The record's R and t: x_camera = R * x_platter + t.
sfm::Pose pose_of_record(const fs::path& path) {
  const nlohmann::json j = read_json(path);
  try {
    sfm::Pose pose;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) pose.rotation(r, c) = j.at("R").at(r).at(c).get<double>();
      pose.translation[r] = j.at("t").at(r).get<double>();
    }
    return pose;
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(path.string() + ": needs R (3 x 3) and t (3 numbers)");
  }
}

}  // namespace

std::optional<ScanGroundTruth> read_scan_ground_truth(const fs::path& scan_root) {
  const fs::path dir = scan_root / "groundtruth";
  if (!fs::is_regular_file(dir / "object.ply") || !fs::is_directory(dir / "cameras")) {
    return std::nullopt;
  }
  ScanGroundTruth truth;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir / "cameras")) {
    if (entry.path().extension() != ".json") continue;
    truth.poses[entry.path().stem().string()] = pose_of_record(entry.path());
  }
  if (truth.poses.empty()) return std::nullopt;
  truth.mesh = cloud::read_ply_mesh(dir / "object.ply");
  return truth;
}

GroundTruthFit fit_to_ground_truth(const sfm::Model& model, const ScanGroundTruth& truth) {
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
  fit.alignment = sfm::align_points(estimated, reference);
  fit.cameras = static_cast<int>(estimated.size());
  double sum = 0;
  for (size_t i = 0; i < estimated.size(); ++i) {
    sum += (fit.alignment.apply(estimated[i]) - reference[i]).squaredNorm();
  }
  fit.camera_rms = std::sqrt(sum / static_cast<double>(estimated.size()));
  return fit;
}

GroundTruthReport measure_against_ground_truth(const fs::path& cloud_ply, const sfm::Model& model,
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

void add_ground_truth_metrics(const GroundTruthReport& report, const fs::path& path) {
  nlohmann::json all = nlohmann::json::object();
  if (fs::exists(path)) {
    all = read_json(path);
  }
  nlohmann::json block = to_json(report.accuracy);
  block["aligned_cameras"] = report.fit.cameras;
  block["camera_rms"] = report.fit.camera_rms;
  block["scale"] = report.fit.alignment.scale;
  all["ground_truth"] = block;
  std::ofstream out(path);
  out << all.dump(2) << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void print_ground_truth(const GroundTruthReport& report, std::ostream& out) {
  out << fmt::format("{:<34}{} cameras, centres {:.4g} RMS after alignment\n", "ground truth frame",
                     report.fit.cameras, report.fit.camera_rms);
  print_accuracy(report.accuracy, out);
}

}  // namespace report
