#include "pipeline/dense_stage.h"

#include <chrono>
#include <cstdio>

#include "cloud/ply.h"
#include "geometry/ring_fit.h"
#include "util/stop_signal.h"

namespace pipeline {

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The camera ring with its axis pointing up, to the cameras' side of the platter. The cameras
// stand upright, so their images' up direction (-y of the camera) gives the sign; their viewing
// direction would not (a turntable camera looks nearly level, and the self-calibration trades
// its tilt for the principal point). Nothing when the registered cameras do not span a ring.
std::optional<geometry::RingFit> camera_ring(const colmap::Model& model) {
  std::vector<Eigen::Vector3d> centres;
  Eigen::Vector3d image_up = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    centres.push_back(image.center());
    image_up += image.rotation.conjugate() * -Eigen::Vector3d::UnitY();
  }
  if (centres.size() < 3) return std::nullopt;
  try {
    geometry::RingFit ring = geometry::fit_ring(centres);
    if (image_up.dot(ring.axis) < 0) ring.axis = -ring.axis;
    return ring;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// The platter in the model's frame: the ring's radius is the camera distance, so it gives the
// scale; the platter's top lies the camera height below the ring's centre.
cloud::PlatterGeometry platter_geometry(const geometry::RingFit& ring,
                                        const TurntableGeometry& machine) {
  cloud::PlatterGeometry g;
  const double unit = ring.radius / machine.camera_distance_mm;
  g.up = ring.axis.cast<float>();
  g.centre = (ring.center - ring.axis * machine.camera_height_mm * unit).cast<float>();
  g.radius = static_cast<float>(machine.platter_diameter_mm / 2 * unit);
  g.unit_mm = static_cast<float>(unit);
  return g;
}

PlatterFrame platter_frame(const cloud::PlatterGeometry& g, const cloud::PlatterCut& cut,
                           const Eigen::Vector3f& first_camera) {
  PlatterFrame frame;
  const Eigen::Vector3f axis = g.up.normalized(), z = cut.normal.normalized();
  frame.origin = g.centre + axis * float(cut.height - cut.expected_height);
  const Eigen::Vector3f towards = first_camera - frame.origin;
  const Eigen::Vector3f x = (towards - towards.dot(z) * z).normalized();
  frame.rotation.row(0) = x;
  frame.rotation.row(1) = z.cross(x);
  frame.rotation.row(2) = z;
  frame.unit_mm = g.unit_mm;
  return frame;
}

bool usable(const std::optional<TurntableGeometry>& t) {
  return t && t->camera_distance_mm > 0 && t->camera_height_mm > 0 && t->platter_diameter_mm > 0;
}

}  // namespace

DenseResult run_dense(const DenseOptions& o, const mvs::Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<geometry::RingFit> ring;
  std::optional<cloud::PlatterGeometry> geometry;  // where the machine puts the platter
  Eigen::Vector3f first_camera = Eigen::Vector3f::Zero();
  mvs::StereoOptions stereo_options = o.stereo;
  if (o.remove_platter) {
    const colmap::Model model = colmap::read_binary_model(o.stereo.workspace / "sparse");
    ring = camera_ring(model);
    if (ring && usable(o.turntable)) geometry = platter_geometry(*ring, *o.turntable);
    if (!model.images.empty()) first_camera = model.images.begin()->second.center().cast<float>();
    if (geometry && o.platter_region) {
      std::vector<Eigen::Vector3f> points;
      for (const auto& [id, point] : model.points) points.push_back(point.xyz.cast<float>());
      std::string why;
      stereo_options.mvs.platter =
          mvs::platter_region(points, *geometry, o.platter_at, o.platter_region_options, &why);
      if (progress) {
        char line[200];
        const auto& region = stereo_options.mvs.platter;
        const double mm = 1 / geometry->unit_mm;
        if (region) {
          std::snprintf(line, sizeof line,
                        "mvs: the working volume is %.0f mm across and %.0f mm high; pixels that "
                        "see only the platter outside it are not matched",
                        2 * region->volume_radius * mm, region->volume_height * mm);
        } else {
          std::snprintf(line, sizeof line, "mvs: every pixel matched (%s)", why.c_str());
        }
        progress(line);
      }
    }
  }
  mvs::StereoResult stereo = mvs::run_dense_stereo(stereo_options, progress);
  DenseResult result;
  result.engine = stereo.engine;
  result.mvs = stereo.mvs;
  result.fused_points = stereo.cloud.size();
  result.stages = std::move(stereo.stages);
  util::throw_if_stopped();

  const auto clean_start = std::chrono::steady_clock::now();
  std::optional<cloud::CleanStep> platter;
  const cloud::PointCloud cleaned = [&] {
    if (!ring) return cloud::clean(stereo.cloud, o.clean, &result.clean);
    platter.emplace();
    std::string why = "no turntable geometry";
    if (geometry) {
      cloud::PlatterCut cut;
      cloud::PointCloud rest =
          cloud::remove_platter_at(stereo.cloud, *geometry, o.platter_at, &cut, &*platter);
      if (cut.refined) {
        result.platter = cut;
        result.frame = platter_frame(*geometry, cut, first_camera);
        return cloud::clean(rest, o.clean, &result.clean);
      }
      why = platter->detail + " (check the profile's [camera] distance_mm and height_mm)";
    }
    const cloud::PointCloud rest =
        cloud::remove_platter(stereo.cloud, ring->axis.cast<float>(), o.platter, &*platter);
    platter->detail = why + ": guessed, " + platter->detail;
    return cloud::clean(rest, o.clean, &result.clean);
  }();
  if (platter) result.clean.steps.insert(result.clean.steps.begin(), *platter);
  result.stages.push_back({"dense_cleanup", since(clean_start), {}});
  util::throw_if_stopped();
  result.cloud = o.stereo.workspace / "cloud.ply";
  cloud::write_ply(cleaned, result.cloud);
  if (progress) {
    progress("cloud: " + std::to_string(cleaned.size()) + " points in " + result.cloud.string());
  }
  result.seconds = since(start);
  return result;
}

}  // namespace pipeline
