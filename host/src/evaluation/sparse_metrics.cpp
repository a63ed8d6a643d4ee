#include "evaluation/sparse_metrics.h"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "geometry/alignment.h"
#include "geometry/ring_fit.h"

namespace evaluation {
namespace {

using nlohmann::json;

geometry::Pose pose_of(const colmap::Image& image) {
  return {image.rotation.toRotationMatrix(), image.translation};
}

double mean_reprojection_error(const colmap::Model& model, size_t* observations) {
  double sum = 0;
  *observations = 0;
  for (const auto& [id, point] : model.points) {
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      const Eigen::Vector3d in_camera = image.rotation * point.xyz + image.translation;
      const Eigen::Vector2d& seen = image.observations.at(element.point2d_index).xy;
      sum += (camera.project(in_camera) - seen).norm();
      ++*observations;
    }
  }
  return *observations ? sum / static_cast<double>(*observations) : 0.0;
}

json optional_json(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

std::string optional_text(const std::optional<double>& value, const char* format) {
  return value ? fmt::format(fmt::runtime(format), *value) : "-";
}

}  // namespace

Metrics compute_metrics(const scanfolder::ScanInput& input, const sfm::ReconstructResult& result,
                        const std::vector<sfm::ReferenceView>* reference) {
  Metrics m;
  m.mode = result.mode;
  m.images = static_cast<int>(input.shots.size());
  m.pairs = result.pairs;
  m.initial_pair = result.initial_pair;
  m.stages = result.stages;
  for (const colmap::StageTiming& stage : result.stages) m.total_seconds += stage.seconds;
  if (result.masks) m.mask_kept_fraction = result.masks->mean_kept_fraction;

  std::map<std::string, const colmap::Image*> image_by_name;
  for (const auto& [id, image] : result.model.images) image_by_name[image.name] = &image;
  m.registered = static_cast<int>(image_by_name.size());
  m.registered_ratio = m.images ? static_cast<double>(m.registered) / m.images : 0.0;
  m.points = result.model.points.size();
  m.mean_reprojection_error_px = mean_reprojection_error(result.model, &m.observations);
  if (m.points) m.mean_track_length = static_cast<double>(m.observations) / m.points;
  if (m.registered)
    m.mean_observations_per_image = static_cast<double>(m.observations) / m.registered;

  // The ring and the angle errors are measured on the poses the images gave: the mapper's, when
  // the final poses were put on its ring.
  const colmap::Model& measured = result.mapper_model ? *result.mapper_model : result.model;
  std::map<std::string, const colmap::Image*> measured_by_name;
  for (const auto& [id, image] : measured.images) measured_by_name[image.name] = &image;
  if (result.mapper_model) m.mapper_registered = static_cast<int>(measured_by_name.size());
  if (result.mapper_registered && !result.mapper_model) {
    m.mapper_registered = *result.mapper_registered;
  }
  if (result.adjustment) {
    const sfm::AdjustmentResult& a = *result.adjustment;
    AdjustmentFigures f;
    f.started_from = result.adjustment_start;
    f.points = m.points;
    f.observations = a.observations;
    f.rms_error_px = a.rms_error_px;
    f.angle_sigma_deg = a.angle_sigma_deg;
    f.slip_deg = a.slip_deg;
    f.rounds = static_cast<int>(a.rounds.size());
    f.seconds = a.seconds;
    f.camera = a.calibration.camera;
    for (const sfm::AdjustmentResult::Slip& slip : a.slipped) {
      f.slipped.push_back({input.shots[slip.shot].name, slip.offset_deg});
    }
    m.adjustment = f;
  }

  // Shots in capture order; the registered ones feed the ring fit and the reference comparison.
  std::vector<size_t> registered_shots, measured_shots;
  bool all_angles = true;
  for (const scanfolder::Shot& shot : input.shots) {
    ShotFigures figures;
    figures.name = shot.name;
    figures.commanded_deg = shot.commanded_deg;
    figures.registered = image_by_name.count(shot.name) > 0;
    if (figures.registered) registered_shots.push_back(m.shots.size());
    if (measured_by_name.count(shot.name)) {
      measured_shots.push_back(m.shots.size());
      all_angles = all_angles && shot.commanded_deg.has_value();
    }
    m.shots.push_back(figures);
  }

  if (measured_shots.size() >= 3) {
    std::vector<Eigen::Vector3d> centers;
    std::vector<double> commanded;
    for (size_t s : measured_shots) {
      centers.push_back(measured_by_name.at(m.shots[s].name)->center());
      if (all_angles) commanded.push_back(*m.shots[s].commanded_deg);
    }
    try {
      const geometry::RingFit fit =
          geometry::fit_ring(centers, all_angles ? std::optional(commanded) : std::nullopt);
      RingFigures ring{fit.radius, fit.rms_residual, fit.rms_residual / fit.radius, {}, {}};
      if (all_angles) {
        ring.rms_angle_error_deg = fit.rms_angle_error_deg;
        ring.max_abs_angle_error_deg = fit.max_abs_angle_error_deg;
        for (size_t k = 0; k < measured_shots.size(); ++k) {
          ShotFigures& shot = m.shots[measured_shots[k]];
          shot.angle_error_deg = fit.angle_sign * fit.angle_error_deg[k];
          shot.measured_deg = *shot.commanded_deg + *shot.angle_error_deg;
        }
      }
      m.ring = ring;
    } catch (const std::invalid_argument&) {
      // Centres on one line: no ring to report.
    }
  }

  if (reference) {
    std::map<std::string, const sfm::ReferenceView*> reference_by_file;
    for (const sfm::ReferenceView& view : *reference) reference_by_file[view.name] = &view;
    std::vector<geometry::Pose> estimated, truth;
    std::vector<size_t> compared;
    for (size_t s : registered_shots) {
      const auto found =
          reference_by_file.find(std::filesystem::path(m.shots[s].name).filename().string());
      if (found == reference_by_file.end()) continue;
      estimated.push_back(pose_of(*image_by_name.at(m.shots[s].name)));
      truth.push_back(found->second->pose);
      compared.push_back(s);
    }
    if (compared.size() >= 3) {
      const geometry::PoseErrors errors = geometry::compare_poses(estimated, truth);
      std::vector<Eigen::Vector3d> truth_centers;
      for (const geometry::Pose& p : truth) truth_centers.push_back(p.center());
      ReferenceFigures figures;
      figures.compared = static_cast<int>(compared.size());
      figures.ring_radius = geometry::fit_ring(truth_centers).radius;
      figures.max_position_error = errors.max_position_error;
      figures.max_position_error_ratio = errors.max_position_error / figures.ring_radius;
      figures.mean_position_error = errors.mean_position_error;
      figures.max_rotation_error_deg = errors.max_rotation_error_deg;
      figures.mean_rotation_error_deg = errors.mean_rotation_error_deg;
      for (size_t k = 0; k < compared.size(); ++k) {
        m.shots[compared[k]].position_error = errors.position_error[k];
        m.shots[compared[k]].rotation_error_deg = errors.rotation_error_deg[k];
      }
      m.reference = figures;
    }
  }
  return m;
}

json to_json(const Metrics& m) {
  json stages = json::array();
  for (const colmap::StageTiming& stage : m.stages) {
    stages.push_back(
        {{"name", stage.name}, {"seconds", stage.seconds}, {"log", stage.log.string()}});
  }
  json shots = json::array();
  for (const ShotFigures& s : m.shots) {
    shots.push_back({{"name", s.name},
                     {"registered", s.registered},
                     {"commanded_deg", optional_json(s.commanded_deg)},
                     {"measured_deg", optional_json(s.measured_deg)},
                     {"angle_error_deg", optional_json(s.angle_error_deg)},
                     {"position_error", optional_json(s.position_error)},
                     {"rotation_error_deg", optional_json(s.rotation_error_deg)}});
  }
  json doc = {{"mode", m.mode},
              {"images", m.images},
              {"registered_images", m.registered},
              {"registered_ratio", m.registered_ratio},
              {"mapper_registered_images",
               m.mapper_registered ? json(*m.mapper_registered) : json(nullptr)},
              {"points", m.points},
              {"observations", m.observations},
              {"mean_track_length", m.mean_track_length},
              {"mean_observations_per_image", m.mean_observations_per_image},
              {"mean_reprojection_error_px", m.mean_reprojection_error_px},
              {"pairs_matched", m.pairs},
              {"mask_kept_fraction", optional_json(m.mask_kept_fraction)},
              {"stages", stages},
              {"total_seconds", m.total_seconds},
              {"shots", shots}};
  doc["initial_pair"] =
      m.initial_pair ? json{m.initial_pair->first, m.initial_pair->second} : json(nullptr);
  doc["ring"] = nullptr;
  if (m.ring) {
    doc["ring"] = {{"radius", m.ring->radius},
                   {"rms_residual", m.ring->rms_residual},
                   {"rms_residual_ratio", m.ring->rms_residual_ratio},
                   {"rms_angle_error_deg", optional_json(m.ring->rms_angle_error_deg)},
                   {"max_abs_angle_error_deg", optional_json(m.ring->max_abs_angle_error_deg)}};
  }
  doc["adjustment"] = nullptr;
  if (m.adjustment) {
    const AdjustmentFigures& a = *m.adjustment;
    json slipped = json::array();
    for (const AdjustmentFigures::Slip& slip : a.slipped) {
      slipped.push_back({{"name", slip.name}, {"offset_deg", slip.offset_deg}});
    }
    doc["adjustment"] = {{"started_from", a.started_from},
                         {"points", a.points},
                         {"observations", a.observations},
                         {"rms_error_px", a.rms_error_px},
                         {"angle_sigma_deg", a.angle_sigma_deg},
                         {"slip_deg", a.slip_deg},
                         {"rounds", a.rounds},
                         {"seconds", a.seconds},
                         {"camera", a.camera},
                         {"slipped", slipped}};
  }
  doc["reference"] = nullptr;
  if (m.reference) {
    const ReferenceFigures& r = *m.reference;
    doc["reference"] = {{"compared_images", r.compared},
                        {"ring_radius", r.ring_radius},
                        {"max_position_error", r.max_position_error},
                        {"max_position_error_ratio", r.max_position_error_ratio},
                        {"mean_position_error", r.mean_position_error},
                        {"max_rotation_error_deg", r.max_rotation_error_deg},
                        {"mean_rotation_error_deg", r.mean_rotation_error_deg}};
  }
  return doc;
}

void print_table(const Metrics& m, std::ostream& out) {
  out << fmt::format("{:<34}{}\n", "mode", m.mode);
  out << fmt::format("{:<34}{}/{} ({:.2f})\n", "registered images", m.registered, m.images,
                     m.registered_ratio);
  if (m.mapper_registered) {
    out << fmt::format("{:<34}{}/{}\n", "registered by the mapper", *m.mapper_registered, m.images);
  }
  out << fmt::format("{:<34}{}\n", "points", m.points);
  out << fmt::format("{:<34}{:.2f}\n", "mean track length", m.mean_track_length);
  out << fmt::format("{:<34}{:.1f}\n", "mean observations per image",
                     m.mean_observations_per_image);
  out << fmt::format("{:<34}{:.3f} px\n", "mean reprojection error", m.mean_reprojection_error_px);
  out << fmt::format("{:<34}{}\n", "image pairs matched", m.pairs);
  if (m.mask_kept_fraction) {
    out << fmt::format("{:<34}{:.1f} %\n", "mask keeps (mean)", 100 * *m.mask_kept_fraction);
  }
  if (m.ring) {
    out << fmt::format("{:<34}{:.4g} (radius {:.4g}, {:.2f} %)\n", "ring-fit residual (RMS)",
                       m.ring->rms_residual, m.ring->radius, 100 * m.ring->rms_residual_ratio);
    if (m.ring->rms_angle_error_deg) {
      out << fmt::format("{:<34}{:.3f}° RMS, {:.3f}° max\n", "angle error vs commanded",
                         *m.ring->rms_angle_error_deg, *m.ring->max_abs_angle_error_deg);
    }
  }
  if (m.adjustment) {
    out << fmt::format("{:<34}from {}, {:.3f} px RMS, prior {:.3f}°, {} slipped\n",
                       "turntable adjustment", m.adjustment->started_from,
                       m.adjustment->rms_error_px, m.adjustment->angle_sigma_deg,
                       m.adjustment->slipped.size());
  }
  if (m.reference) {
    out << fmt::format("{:<34}{:.4g} max ({:.2f} % of ring radius), {:.4g} mean\n",
                       "position error vs reference", m.reference->max_position_error,
                       100 * m.reference->max_position_error_ratio,
                       m.reference->mean_position_error);
    out << fmt::format("{:<34}{:.3f}° max, {:.3f}° mean\n", "rotation error vs reference",
                       m.reference->max_rotation_error_deg, m.reference->mean_rotation_error_deg);
  }
  for (const colmap::StageTiming& stage : m.stages) {
    out << fmt::format("{:<34}{:.1f} s\n", "time: " + stage.name, stage.seconds);
  }
  out << fmt::format("{:<34}{:.1f} s\n", "time: total", m.total_seconds);
  out << fmt::format("\n{:<22}{:>5}{:>11}{:>11}{:>9}{:>11}{:>9}\n", "shot", "reg", "commanded",
                     "measured", "error", "pos err", "rot err");
  for (const ShotFigures& s : m.shots) {
    out << fmt::format(
        "{:<22}{:>5}{:>11}{:>11}{:>9}{:>11}{:>9}\n", s.name, s.registered ? "yes" : "NO",
        optional_text(s.commanded_deg, "{:.2f}"), optional_text(s.measured_deg, "{:.2f}"),
        optional_text(s.angle_error_deg, "{:+.3f}"), optional_text(s.position_error, "{:.4g}"),
        optional_text(s.rotation_error_deg, "{:.3f}"));
  }
}

}  // namespace evaluation
