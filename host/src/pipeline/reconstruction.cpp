#include "pipeline/reconstruction.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <map>
#include <ostream>

#include "evaluation/ground_truth_accuracy.h"
#include "evaluation/sparse_metrics.h"
#include "pipeline/dense_stage.h"
#include "pipeline/metrics_json.h"
#include "pipeline/progress_lines.h"
#include "pipeline/report_stage.h"
#include "pipeline/workspace.h"
#include "profile/machine_profile.h"
#include "scanfolder/angle_list.h"
#include "scanfolder/records.h"
#include "sfm/reference_poses.h"
#include "sfm/sparse_reconstruction.h"
#include "sfm/turntable_calibration.h"
#include "util/disk_space.h"
#include "util/stop_signal.h"

namespace pipeline {
namespace fs = std::filesystem;
using sfm::ReferenceView;
using sfm::TurntableCalibration;

namespace {

scanfolder::ScanInput open_with_angles(const fs::path& dir,
                                       const std::optional<fs::path>& angles_file) {
  scanfolder::ScanInput input = scanfolder::open_input(dir);
  if (angles_file) scanfolder::apply_angles(input, scanfolder::read_angle_list(*angles_file));
  return input;
}

void print_calibration(const TurntableCalibration& cal, const fs::path& path, std::ostream& out) {
  out << fmt::format("turntable calibration from {} ({} images)\n", cal.source, cal.images);
  out << fmt::format("  camera {} {}x{} fx {:.2f} fy {:.2f} cx {:.2f} cy {:.2f}", cal.camera.model,
                     cal.camera.width, cal.camera.height, cal.camera.fx, cal.camera.fy,
                     cal.camera.cx, cal.camera.cy);
  if (cal.camera.model == "SIMPLE_RADIAL") out << fmt::format(" k1 {:.5f}", cal.camera.k1);
  out << fmt::format(
      "\n  ring radius {:.5g}, height {:.5g}, residual {:.3g} ({:.2f} % of radius)\n", cal.radius,
      cal.height, cal.ring_rms_residual, 100 * cal.ring_rms_residual / cal.radius);
  out << fmt::format("  angle error vs commanded {:.3f}° RMS; turning sign {:+d}\n",
                     cal.rms_angle_error_deg, cal.angle_sign);
  out << "  stored in " << path.string() << '\n';
}

TurntableCalibration calibration_from_reference(const scanfolder::ScanInput& input,
                                                const fs::path& reference_file) {
  std::map<std::string, ReferenceView> by_name;
  for (const ReferenceView& view : sfm::read_reference_views(reference_file))
    by_name[view.name] = view;
  std::vector<geometry::Pose> poses;
  std::vector<double> angles;
  std::vector<bool> flips;
  std::optional<Eigen::Matrix3d> k;
  for (const scanfolder::Shot& shot : input.shots) {
    const auto found = by_name.find(fs::path(shot.name).filename().string());
    if (found == by_name.end() || !shot.commanded_deg) continue;
    poses.push_back(found->second.pose);
    angles.push_back(*shot.commanded_deg);
    flips.push_back(shot.upside_down);
    if (!k) k = found->second.k;
  }
  if (poses.size() < 3) {
    throw std::runtime_error(reference_file.string() + ": fewer than 3 of its views are images " +
                             "with known angles in " + input.root.string());
  }
  const fs::path first = input.image_dir / input.shots.front().name;
  const cv::Mat image = cv::imread(first.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error(first.string() + ": cannot be decoded as an image");
  return sfm::calibrate_turntable(poses, angles, flips, Eigen::Vector3d::Zero(),
                                  sfm::intrinsics_from_k(*k, image.cols, image.rows),
                                  "reference poses " + reference_file.string());
}

// The calibration of the last uncalibrated reconstruction in `ws`: from the mapper's own poses
// (<ws>/incremental) when it put them on the ring, else from <ws>/sparse.
TurntableCalibration calibration_from_model(const scanfolder::ScanInput& input,
                                            const fs::path& ws) {
  const fs::path mapper_model = ws / "incremental";
  const fs::path model_dir = colmap::has_binary_model(mapper_model) ? mapper_model : ws / "sparse";
  if (!colmap::has_binary_model(model_dir)) {
    throw std::runtime_error("no sparse model in " + model_dir.string() +
                             ": run `scanhost reconstruct` on this input first (uncalibrated)");
  }
  return sfm::calibrate_from_model(input, colmap::read_binary_model(model_dir),
                                   "model " + model_dir.string());
}

// The machine a scan folder was taken on: what scan.json recorded of its profile, and what it did
// not record (an older scan) from the machine profile file; 0 when neither has it.
class RecordedMachine {
 public:
  RecordedMachine(const fs::path& scan, fs::path profile)
      : recorded_(scanfolder::read_manifest(scan).profile), profile_(std::move(profile)) {}

  template <typename Field>
  double value(const char* key, Field profile::MachineProfile::*field) const {
    if (recorded_.is_object() && recorded_.contains(key) && recorded_[key].is_number()) {
      return recorded_[key].get<double>();
    }
    return file() ? static_cast<double>((*file_).*field) : 0.0;
  }
  // The same for a figure the profile computes.
  double value(const char* key, double (profile::MachineProfile::*computed)() const) const {
    if (recorded_.is_object() && recorded_.contains(key) && recorded_[key].is_number()) {
      return recorded_[key].get<double>();
    }
    return file() ? ((*file_).*computed)() : 0.0;
  }

 private:
  bool file() const {
    if (!file_ && fs::is_regular_file(profile_)) file_ = profile::load_profile(profile_);
    return file_.has_value();
  }
  nlohmann::json recorded_;
  fs::path profile_;
  mutable std::optional<profile::MachineProfile> file_;  // read only for a key scan.json lacks
};

}  // namespace

SparseStage run_sparse_stage(const ReconstructCommand& command, std::ostream& out) {
  SparseStage stage{open_with_angles(command.input, command.angles), {}, {}, {}};
  const scanfolder::ScanInput& input = stage.input;
  sfm::ReconstructOptions options;
  options.workspace = stage.workspace =
      workspace_for(command.input, input.is_scan_folder, command.out);
  claim_workspace(stage.workspace, input.is_scan_folder && !command.out);
  options.neighbours = command.neighbours;
  options.masks = command.masks;
  options.turntable_adjustment = command.poses == ReconstructCommand::Poses::kTurntable;
  options.ring_poses = command.poses != ReconstructCommand::Poses::kMapper;
  if (input.is_scan_folder) {
    const RecordedMachine machine(input.root, command.profile);
    sfm::NominalTurntable nominal;
    nominal.camera_distance_mm =
        machine.value("camera_distance_mm", &profile::MachineProfile::camera_distance_mm);
    nominal.camera_height_mm =
        machine.value("camera_height_mm", &profile::MachineProfile::camera_height_mm);
    nominal.aim_height_mm =
        machine.value("camera_aim_height_mm", &profile::MachineProfile::camera_aim_height_mm);
    nominal.focal_px = machine.value("camera_focal_px", &profile::MachineProfile::camera_focal_px);
    nominal.image_width = static_cast<int>(
        machine.value("camera_image_width", &profile::MachineProfile::camera_image_width));
    if (nominal.camera_distance_mm > 0 && nominal.focal_px > 0) options.nominal = nominal;
    const double sigma =
        machine.value("angle_sigma_deg", &profile::MachineProfile::angle_sigma_deg);
    if (sigma > 0) options.adjustment.angle_sigma_deg = sigma;
  }
  options.threads = command.threads;
  options.colmap = command.colmap;
  options.progress = [&out](const std::string& line) { out << line << std::endl; };
  if (!command.uncalibrated) {
    const fs::path path = command.calibration ? *command.calibration
                                              : sfm::calibration_path_for_profile(command.profile);
    if (command.calibration || fs::exists(path)) {
      if (!input.has_angles() && !command.calibration) {
        out << "turntable calibration " << path.string()
            << " not used: the images have no angles\n";
      } else {
        options.calibration = sfm::load_calibration(path);
        out << "using turntable calibration " << path.string() << '\n';
      }
    }
  }
  std::optional<std::vector<ReferenceView>> reference;
  if (command.ground_truth) reference = sfm::read_reference_views(*command.ground_truth);

  stage.result = sfm::reconstruct(input, options);
  stage.metrics =
      evaluation::compute_metrics(input, stage.result, reference ? &*reference : nullptr);
  return stage;
}

namespace {

// The dense stage on the sparse stage's workspace: cloud.ply.
DenseResult run_dense_stage(const SparseStage& stage, const ReconstructCommand& command,
                            std::ostream& out) {
  DenseOptions options;
  options.stereo.workspace = stage.workspace;
  options.stereo.image_dir = stage.input.image_dir;
  options.stereo.max_image_size = command.dense_image_size;
  options.remove_platter = stage.input.is_scan_folder && command.remove_platter;
  if (options.remove_platter) {
    const RecordedMachine machine(stage.input.root, command.profile);
    TurntableGeometry t;
    t.camera_distance_mm =
        machine.value("camera_distance_mm", &profile::MachineProfile::camera_distance_mm);
    t.camera_height_mm =
        machine.value("camera_height_mm", &profile::MachineProfile::camera_height_mm);
    t.platter_diameter_mm =
        machine.value("platter_diameter_mm", &profile::MachineProfile::platter_diameter_mm);
    options.turntable = t;
  }
  options.clean.dbscan_options.eps = command.dbscan_eps;
  options.clean.dbscan_options.min_points = command.dbscan_min_points;
  options.stereo.colmap = command.colmap;
  options.stereo.threads = command.threads;
  ProgressLines progress(out, command.interactive);
  return run_dense(options, [&progress](const std::string& line) { progress(line); });
}

void print_dense(const DenseResult& dense, std::ostream& out) {
  out << fmt::format("\ndense ({}): {} fused points", dense.engine, dense.fused_points);
  for (const cloud::CleanStep& step : dense.clean.steps) {
    out << fmt::format(", {} {} -> {}", step.name, step.before, step.after);
  }
  out << fmt::format(" in {:.1f} s\ncloud: {}\n", dense.seconds, dense.cloud.string());
}

void print_mesh(const MeshResult& mesh, std::ostream& out) {
  const mesh::Topology& t = mesh.topology;
  const char* volume_units = mesh.units == "mm" ? " mm3" : "";
  out << fmt::format(
      "mesh ({}): {} triangles, {}, {} part{}, volume {:.0f}{} in {:.1f} s (Poisson depth {})\n"
      "  trimmed{}: {} vertices far from the cloud, {} outside the visual hull of {} views; {} "
      "holes closed\n"
      "  print: {}, {}, {}; web ({} triangles): {}\n",
      mesh.units, t.triangles,
      t.watertight() ? "watertight" : fmt::format("{} open edges", t.open_edges), t.components,
      t.components == 1 ? "" : "s", t.volume, volume_units, mesh.seconds, mesh.depth,
      mesh.trim_undone ? " (undone: it left the surface open)" : "", mesh.unsupported_vertices,
      mesh.outside_hull_vertices, mesh.hull_views, mesh.holes_closed, mesh.stl.string(),
      mesh.obj.string(), mesh.ply.string(), mesh.web_triangles, mesh.glb.string());
}

// A simulated scan knows its object: how close the cloud came, in the platter frame.
std::optional<evaluation::GroundTruthReport> evaluate_against_ground_truth(const SparseStage& stage,
                                                                           const DenseResult& dense,
                                                                           std::ostream& out) {
  if (!stage.input.is_scan_folder) return std::nullopt;
  const auto truth = evaluation::read_scan_ground_truth(stage.input.root);
  if (!truth) return std::nullopt;
  evaluation::GroundTruthReport judged =
      evaluation::measure_against_ground_truth(dense.cloud, stage.result.model, *truth);
  out << "\nagainst the ground truth (groundtruth/object.ply)\n";
  evaluation::print_ground_truth(judged, out);
  return judged;
}

}  // namespace

fs::path default_profile() {
  return SCANNER_DEFAULT_PROFILE;
}

namespace {

// The workspace a failed run wrote into, when it got as far as claiming one: its input could be
// read and the workspace is scanhost's. A run refused for its input (a corrupt image, say) leaves
// the workspace of an earlier run as it was.
std::optional<fs::path> claimed_workspace(const ReconstructCommand& command) {
  try {
    const scanfolder::ScanInput input = open_with_angles(command.input, command.angles);
    const fs::path ws = workspace_for(command.input, input.is_scan_folder, command.out);
    if (fs::is_regular_file(ws / kWorkspaceMarker)) return ws;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// A failed run leaves what it had (metrics.json with the figures so far and the failure) and the
// report that says why.
void record_failure(const ReconstructCommand& command, ReconstructionMetrics& metrics,
                    const std::string& stage, const std::string& message, std::ostream& out) {
  const std::optional<fs::path> ws = claimed_workspace(command);
  if (!ws) return;
  metrics.failure = Failure{stage, message};
  try {
    write_metrics_json(metrics, *ws / "metrics.json");
  } catch (const std::exception& e) {
    out << "metrics.json not written: " << e.what() << '\n';
  }
  write_report_of(command.input, *ws, {}, out);
}

}  // namespace

int run_reconstruct(const ReconstructCommand& command, std::ostream& out, std::ostream& err) {
  const util::StopSignals signals;
  ReconstructionMetrics metrics;
  std::string stage_name = "sparse";
  std::optional<fs::path> workspace;
  try {
    const SparseStage stage = run_sparse_stage(command, out);
    workspace = stage.workspace;
    const fs::path metrics_path = stage.workspace / "metrics.json";
    metrics.sparse = stage.metrics;
    out << '\n';
    evaluation::print_table(stage.metrics, out);
    out << "\nmodel: " << stage.result.model_dir.string() << "\nmetrics: " << metrics_path.string()
        << '\n';
    if (command.dense) {
      stage_name = "dense";
      metrics.dense = run_dense_stage(stage, command, out);
      print_dense(*metrics.dense, out);
      if (command.mesh) {
        stage_name = "mesh";
        MeshOptions mesh;
        mesh.open_bottom = command.open_bottom;
        mesh.texture = command.texture;
        mesh.poisson.threads = command.threads > 0 ? command.threads : 0;
        metrics.mesh = run_mesh_stage(*metrics.dense, stage.workspace, mesh);
        print_mesh(*metrics.mesh, out);
      }
      stage_name = "evaluation";
      metrics.ground_truth = evaluate_against_ground_truth(stage, *metrics.dense, out);
    }
    write_metrics_json(metrics, metrics_path);
    if (command.dense && !command.keep_workspace) {
      const uintmax_t freed = prune_workspace(stage.workspace);
      out << fmt::format(
          "\nworkspace pruned: {:.0f} MB of dense intermediates removed "
          "(--keep-workspace keeps them)\n",
          static_cast<double>(freed) / 1e6);
    }
    write_report_of(command.input, stage.workspace, {}, out);
    return 0;
  } catch (const util::Interrupted&) {
    if (workspace) {  // the figures so far are not lost
      try {
        write_metrics_json(metrics, *workspace / "metrics.json");
      } catch (const std::exception&) {
      }
    }
    err << "scanhost reconstruct: interrupted; the scan folder " << command.input.string()
        << " is as it was: run the same command again to start over\n";
    return 130;
  } catch (const std::exception& e) {
    err << "scanhost reconstruct: " << e.what() << '\n';
    const std::string what = e.what();
    const std::optional<std::string> full =
        util::disk_full_note(command.out ? *command.out : command.input);
    if (full && what.find(" is full (") == std::string::npos) err << "  " << *full << '\n';
    record_failure(command, metrics, stage_name, what, out);
    return 1;
  }
}

int run_calibrate(const CalibrateCommand& command, std::ostream& out, std::ostream& err) {
  const util::StopSignals signals;
  try {
    if (!command.calibration && !fs::is_regular_file(command.profile)) {
      throw std::runtime_error("machine profile " + command.profile.string() +
                               " not found: the calibration is stored beside it (give --profile)");
    }
    const scanfolder::ScanInput input = open_with_angles(command.input, command.angles);
    if (!input.has_angles()) {
      throw std::runtime_error("calibration needs each image's commanded angle (give --angles)");
    }
    const TurntableCalibration cal =
        command.ground_truth
            ? calibration_from_reference(input, *command.ground_truth)
            : calibration_from_model(
                  input, workspace_for(command.input, input.is_scan_folder, command.out));
    if (cal.ring_rms_residual > sfm::kMaxRingResidualRatio * cal.radius) {
      throw std::runtime_error(fmt::format(
          "the camera centres are {:.1f} % of the radius off a ring (limit {:.0f} %): this "
          "reconstruction is not good enough to calibrate from",
          100 * cal.ring_rms_residual / cal.radius, 100 * sfm::kMaxRingResidualRatio));
    }
    const fs::path path = command.calibration ? *command.calibration
                                              : sfm::calibration_path_for_profile(command.profile);
    sfm::save_calibration(cal, path);
    print_calibration(cal, path, out);
    return 0;
  } catch (const util::Interrupted&) {
    err << "scanhost calibrate: interrupted; nothing was saved\n";
    return 130;
  } catch (const std::exception& e) {
    err << "scanhost calibrate: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace pipeline
