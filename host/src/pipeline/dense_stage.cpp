#include "pipeline/dense_stage.h"

#include <chrono>

#include "cloud/ply.h"
#include "geometry/ring_fit.h"

namespace pipeline {
namespace fs = std::filesystem;

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The turntable axis, pointing to the cameras' side (they look down on the platter, which is seen
// only from above): the normal of the camera ring, signed against the mean viewing direction.
// Nothing when the registered cameras do not span a ring.
std::optional<Eigen::Vector3f> platter_up(const colmap::Model& model) {
  std::vector<Eigen::Vector3d> centres;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    centres.push_back(image.center());
    forward += image.rotation.conjugate() * Eigen::Vector3d::UnitZ();
  }
  if (centres.size() < 3) return std::nullopt;
  try {
    const Eigen::Vector3d axis = geometry::fit_ring(centres).axis;
    return (forward.dot(axis) > 0 ? -axis : axis).cast<float>();
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

mvs::StereoOptions stereo_options(const DenseOptions& o) {
  mvs::StereoOptions s;
  s.workspace = o.workspace;
  s.image_dir = o.image_dir;
  s.max_image_size = o.max_image_size;
  s.mvs = o.mvs;
  s.fusion_min_pixels = o.fusion_min_pixels;
  s.colmap_cuda = o.colmap_cuda;
  s.colmap = o.colmap;
  s.threads = o.threads;
  return s;
}

}  // namespace

int poisson_trim_for(size_t points) {
  if (points < 20000) return 0;
  if (points < 200000) return 4;
  return 7;
}

DenseResult run_dense(const DenseOptions& o, const mvs::Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  mvs::StereoResult stereo = mvs::run_dense_stereo(stereo_options(o), progress);
  DenseResult result;
  result.engine = stereo.engine;
  result.mvs = stereo.mvs;
  result.fused_points = stereo.cloud.size();
  result.stages = std::move(stereo.stages);

  const auto clean_start = std::chrono::steady_clock::now();
  const std::optional<Eigen::Vector3f> up =
      o.remove_platter ? platter_up(colmap::read_binary_model(o.workspace / "sparse"))
                       : std::nullopt;
  std::optional<cloud::CleanStep> platter;
  const cloud::PointCloud cleaned = [&] {
    if (!up) return cloud::clean(stereo.cloud, o.clean, &result.clean);
    platter.emplace();
    return cloud::clean(cloud::remove_platter(stereo.cloud, *up, o.platter, &*platter), o.clean,
                        &result.clean);
  }();
  if (platter) result.clean.steps.insert(result.clean.steps.begin(), *platter);
  result.stages.push_back({"dense_cleanup", since(clean_start), {}});
  result.cloud = o.workspace / "cloud.ply";
  cloud::write_ply(cleaned, result.cloud);
  if (progress) {
    progress("cloud: " + std::to_string(cleaned.size()) + " points in " + result.cloud.string());
  }
  if (o.mesh) {
    colmap::ColmapRunner colmap(o.workspace / "logs", progress, o.colmap);
    const int trim = o.mesh_trim ? *o.mesh_trim : poisson_trim_for(cleaned.size());
    const fs::path mesh = o.workspace / "mesh.ply";
    colmap.run("dense_mesh", "poisson_mesher",
               {"--input_path", result.cloud.string(), "--output_path", mesh.string(),
                "--PoissonMeshing.trim", std::to_string(trim), "--PoissonMeshing.num_threads",
                std::to_string(o.threads)});
    result.mesh = mesh;
    const std::vector<colmap::StageTiming> meshing = colmap.timings();
    result.stages.insert(result.stages.end(), meshing.begin(), meshing.end());
  }
  result.seconds = since(start);
  return result;
}

}  // namespace pipeline
