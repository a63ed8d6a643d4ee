#include "mvs/dense.h"

#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>

#include "cloud/ply.h"
#include "sfm/colmap_model.h"
#include "sfm/ring_fit.h"
#include "util/process.h"

namespace mvs {
namespace fs = std::filesystem;

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The turntable axis, pointing to the cameras' side (they look down on the platter, which is seen
// only from above): the normal of the camera ring, signed against the mean viewing direction.
// Nothing when the registered cameras do not span a ring.
std::optional<Eigen::Vector3f> platter_up(const sfm::Model& model) {
  std::vector<Eigen::Vector3d> centres;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    centres.push_back(image.center());
    forward += image.rotation.conjugate() * Eigen::Vector3d::UnitZ();
  }
  if (centres.size() < 3) return std::nullopt;
  try {
    const Eigen::Vector3d axis = sfm::fit_ring(centres).axis;
    return (forward.dot(axis) > 0 ? -axis : axis).cast<float>();
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// Undistorts the SfM masks exactly as the images: image_undistorter run on links named as the
// images. Returns false when the workspace has no masks.
bool undistort_masks(const DenseOptions& o, sfm::ColmapRunner& colmap,
                     const std::vector<std::string>& names) {
  const fs::path masks = o.workspace / "masks";
  if (!fs::is_directory(masks)) return false;
  const fs::path links = o.workspace / "dense-mask-links", out = o.workspace / "dense-masks";
  fs::remove_all(links);
  fs::remove_all(out);
  for (const std::string& name : names) {
    const fs::path mask = masks / (name + ".png");
    if (!fs::exists(mask)) throw std::runtime_error("mask " + mask.string() + " is missing");
    fs::create_directories((links / name).parent_path());
    fs::create_symlink(fs::absolute(mask), links / name);
  }
  colmap.run("dense_masks", "image_undistorter",
             {"--image_path", links.string(), "--input_path", (o.workspace / "sparse").string(),
              "--output_path", out.string(), "--output_type", "COLMAP", "--max_image_size",
              std::to_string(o.max_image_size)});
  fs::remove_all(o.workspace / "dense" / "masks");
  fs::rename(out / "images", o.workspace / "dense" / "masks");
  fs::remove_all(links);
  fs::remove_all(out);
  return true;
}

// image_undistorter --max_image_size shrinks the images but keeps the model's full-size cameras,
// and stereo_fusion then takes each point's colour from the wrong pixel (the top-left corner of
// the full-size frame: black). Rescales each camera and its observations to its image's size, as
// COLMAP's Camera::Rescale does, so that every later stage sees one consistent size.
void fit_cameras_to_images(const fs::path& dense, sfm::ColmapRunner& colmap) {
  sfm::Model model = sfm::read_binary_model(dense / "sparse");
  std::map<uint32_t, Eigen::Vector2d> scales;
  for (auto& [id, image] : model.images) {
    const fs::path path = dense / "images" / image.name;
    const cv::Mat bitmap = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (bitmap.empty()) throw std::runtime_error(path.string() + ": missing or not an image");
    const sfm::Camera& camera = model.cameras.at(image.camera_id);
    const Eigen::Vector2d scale(double(bitmap.cols) / double(camera.width),
                                double(bitmap.rows) / double(camera.height));
    const auto [it, added] = scales.emplace(image.camera_id, scale);
    if (!added && !it->second.isApprox(scale)) {
      throw std::runtime_error("images of camera " + std::to_string(image.camera_id) +
                               " were undistorted to different sizes");
    }
    for (sfm::Observation& o : image.observations) o.xy = o.xy.cwiseProduct(scale);
  }
  if (std::all_of(scales.begin(), scales.end(),
                  [](const auto& s) { return s.second.isApprox(Eigen::Vector2d(1, 1)); })) {
    return;
  }
  for (const auto& [id, scale] : scales) {
    sfm::Camera& camera = model.cameras.at(id);
    if (camera.model != sfm::CameraModel::kPinhole) {
      throw std::runtime_error("undistorted camera " + std::to_string(id) + " is not PINHOLE");
    }
    camera.width = uint64_t(std::lround(double(camera.width) * scale.x()));
    camera.height = uint64_t(std::lround(double(camera.height) * scale.y()));
    camera.params = {camera.params[0] * scale.x(), camera.params[1] * scale.y(),
                     camera.params[2] * scale.x(), camera.params[3] * scale.y()};
  }
  const fs::path text = dense / "sparse-fitted";
  sfm::write_text_model(model, text);
  colmap.run("dense_fit_cameras", "model_converter",
             {"--input_path", text.string(), "--output_path", (dense / "sparse").string(),
              "--output_type", "BIN"});
  fs::remove_all(text);
}

}  // namespace

int poisson_trim_for(size_t points) {
  if (points < 20000) return 0;
  if (points < 200000) return 4;
  return 7;
}

bool colmap_has_cuda(const std::string& colmap) {
  const auto result = util::run_process({colmap, "-h"});
  return result && result->output.find("without CUDA") == std::string::npos &&
         result->output.find("with CUDA") != std::string::npos;
}

DenseResult run_dense(const DenseOptions& o, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path sparse = o.workspace / "sparse", dense = o.workspace / "dense";
  if (!sfm::has_binary_model(sparse)) {
    throw std::runtime_error("no sparse model in " + sparse.string() +
                             ": run the sparse reconstruction first");
  }
  if (!fs::is_directory(o.image_dir)) {
    throw std::runtime_error("image folder " + o.image_dir.string() + " does not exist");
  }
  sfm::ColmapRunner colmap(o.workspace / "logs", progress, o.colmap);
  const sfm::Model model = sfm::read_binary_model(sparse);
  std::vector<std::string> names;
  for (const auto& [id, image] : model.images) names.push_back(image.name);
  fs::remove_all(dense);
  colmap.run("dense_undistort", "image_undistorter",
             {"--image_path", o.image_dir.string(), "--input_path", sparse.string(),
              "--output_path", dense.string(), "--output_type", "COLMAP", "--max_image_size",
              std::to_string(o.max_image_size)});
  undistort_masks(o, colmap, names);
  fit_cameras_to_images(dense, colmap);

  DenseResult result;
  const bool cuda = o.colmap_cuda ? *o.colmap_cuda : colmap_has_cuda(o.colmap);
  std::vector<sfm::StageTiming> own;
  if (cuda) {
    result.engine = "colmap-patch_match_stereo";
    colmap.run("dense_patch_match", "patch_match_stereo",
               {"--workspace_path", dense.string(), "--workspace_format", "COLMAP",
                "--PatchMatchStereo.geom_consistency", "true"});
  } else {
    result.engine = "cpu-patchmatch";
    const auto mvs_start = std::chrono::steady_clock::now();
    result.mvs = run_mvs(dense, o.mvs, progress);
    own.push_back({"dense_cpu_patchmatch", since(mvs_start), {}});
  }
  const fs::path fused = dense / "fused.ply";
  colmap.run("dense_fusion", "stereo_fusion",
             {"--workspace_path", dense.string(), "--workspace_format", "COLMAP", "--input_type",
              "geometric", "--output_path", fused.string(), "--StereoFusion.num_threads",
              std::to_string(o.threads), "--StereoFusion.min_num_pixels",
              std::to_string(o.fusion_min_pixels)});
  const cloud::PointCloud raw = cloud::read_ply_cloud(fused);
  result.fused_points = raw.size();
  if (raw.empty()) {
    throw std::runtime_error("stereo_fusion fused no point (" + fused.string() +
                             " is empty): the depth maps do not agree between views");
  }
  const auto clean_start = std::chrono::steady_clock::now();
  std::optional<cloud::CleanStep> platter;
  const cloud::PointCloud cleaned = [&] {
    const std::optional<Eigen::Vector3f> up = o.remove_platter ? platter_up(model) : std::nullopt;
    if (!up) return cloud::clean(raw, o.clean, &result.clean);
    platter.emplace();
    return cloud::clean(cloud::remove_platter(raw, *up, o.platter, &*platter), o.clean,
                        &result.clean);
  }();
  if (platter) result.clean.steps.insert(result.clean.steps.begin(), *platter);
  own.push_back({"dense_cleanup", since(clean_start), {}});
  result.cloud = o.workspace / "cloud.ply";
  cloud::write_ply(cleaned, result.cloud);
  if (progress)
    progress("cloud: " + std::to_string(cleaned.size()) + " points in " + result.cloud.string());
  if (o.mesh) {
    const int trim = o.mesh_trim ? *o.mesh_trim : poisson_trim_for(cleaned.size());
    const fs::path mesh = o.workspace / "mesh.ply";
    colmap.run("dense_mesh", "poisson_mesher",
               {"--input_path", result.cloud.string(), "--output_path", mesh.string(),
                "--PoissonMeshing.trim", std::to_string(trim), "--PoissonMeshing.num_threads",
                std::to_string(o.threads)});
    result.mesh = mesh;
  }
  result.stages = colmap.timings();
  result.stages.insert(result.stages.end(), own.begin(), own.end());
  result.seconds = since(start);
  return result;
}

void add_dense_metrics(const DenseResult& r, const fs::path& path) {
  nlohmann::json all = nlohmann::json::object();
  if (fs::exists(path)) {
    std::ifstream in(path);
    all = nlohmann::json::parse(in, nullptr, false);
    if (all.is_discarded() || !all.is_object()) {
      throw std::runtime_error(path.string() + " is not a JSON object: not overwritten");
    }
  }
  nlohmann::json dense = {{"engine", r.engine},
                          {"fused_points", r.fused_points},
                          {"cloud", r.cloud.string()},
                          {"total_seconds", r.seconds},
                          {"eps", r.clean.eps}};
  if (r.mesh) dense["mesh"] = r.mesh->string();
  if (r.mvs.views) {
    dense["mvs"] = {{"views", r.mvs.views},
                    {"seconds", r.mvs.seconds},
                    {"seconds_per_view", r.mvs.seconds_per_view},
                    {"depth_pixels", r.mvs.depth_pixels}};
  }
  for (const auto& step : r.clean.steps) {
    dense["cleanup"].push_back({{"step", step.name},
                                {"points_before", step.before},
                                {"points_after", step.after},
                                {"seconds", step.seconds},
                                {"detail", step.detail}});
  }
  for (const auto& stage : r.stages) {
    dense["stages"].push_back({{"name", stage.name}, {"seconds", stage.seconds}});
  }
  all["dense"] = dense;
  std::ofstream out(path, std::ios::trunc);
  out << all.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace mvs
