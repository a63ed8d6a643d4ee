#include "mvs/dense_stereo.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "cloud/ply.h"
#include "colmap/model.h"
#include "util/process.h"

namespace mvs {
namespace fs = std::filesystem;

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// image_undistorter's --max_image_size: its "no limit" is -1 (0 fails a check and aborts).
std::string undistorted_size(const StereoOptions& o) {
  return std::to_string(o.max_image_size > 0 ? o.max_image_size : -1);
}

// Undistorts the masks exactly as the images: image_undistorter run on links named as the
// images. The dense stage's own (mvs-masks/, sfm/masks.h) when the sparse stage wrote them, else
// the SfM's. Returns false when the workspace has no masks.
bool undistort_masks(const StereoOptions& o, colmap::ColmapRunner& colmap,
                     const std::vector<std::string>& names) {
  fs::path masks = o.workspace / "mvs-masks";
  if (!fs::is_directory(masks)) masks = o.workspace / "masks";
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
              undistorted_size(o)});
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
void fit_cameras_to_images(const fs::path& dense, colmap::ColmapRunner& colmap) {
  colmap::Model model = colmap::read_binary_model(dense / "sparse");
  std::map<uint32_t, Eigen::Vector2d> scales;
  for (auto& [id, image] : model.images) {
    const fs::path path = dense / "images" / image.name;
    const cv::Mat bitmap = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (bitmap.empty()) throw std::runtime_error(path.string() + ": missing or not an image");
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    const Eigen::Vector2d scale(double(bitmap.cols) / double(camera.width),
                                double(bitmap.rows) / double(camera.height));
    const auto [it, added] = scales.emplace(image.camera_id, scale);
    if (!added && !it->second.isApprox(scale)) {
      throw std::runtime_error("images of camera " + std::to_string(image.camera_id) +
                               " were undistorted to different sizes");
    }
    for (colmap::Observation& o : image.observations) o.xy = o.xy.cwiseProduct(scale);
  }
  if (std::all_of(scales.begin(), scales.end(),
                  [](const auto& s) { return s.second.isApprox(Eigen::Vector2d(1, 1)); })) {
    return;
  }
  for (const auto& [id, scale] : scales) {
    colmap::Camera& camera = model.cameras.at(id);
    if (camera.model != colmap::CameraModel::kPinhole) {
      throw std::runtime_error("undistorted camera " + std::to_string(id) + " is not PINHOLE");
    }
    camera.width = uint64_t(std::lround(double(camera.width) * scale.x()));
    camera.height = uint64_t(std::lround(double(camera.height) * scale.y()));
    camera.params = {camera.params[0] * scale.x(), camera.params[1] * scale.y(),
                     camera.params[2] * scale.x(), camera.params[3] * scale.y()};
  }
  const fs::path text = dense / "sparse-fitted";
  colmap::write_text_model(model, text);
  colmap.run("dense_fit_cameras", "model_converter",
             {"--input_path", text.string(), "--output_path", (dense / "sparse").string(),
              "--output_type", "BIN"});
  fs::remove_all(text);
}

}  // namespace

bool colmap_has_cuda(const std::string& colmap) {
  const auto result = util::run_process({colmap, "-h"});
  return result && result->output.find("without CUDA") == std::string::npos &&
         result->output.find("with CUDA") != std::string::npos;
}

StereoResult run_dense_stereo(const StereoOptions& o, const Progress& progress) {
  const fs::path sparse = o.workspace / "sparse", dense = o.workspace / "dense";
  if (!colmap::has_binary_model(sparse)) {
    throw std::runtime_error("no sparse model in " + sparse.string() +
                             ": run the sparse reconstruction first");
  }
  if (!fs::is_directory(o.image_dir)) {
    throw std::runtime_error("image folder " + o.image_dir.string() + " does not exist");
  }
  colmap::ColmapRunner colmap(o.workspace / "logs", progress, o.colmap);
  const colmap::Model model = colmap::read_binary_model(sparse);
  std::vector<std::string> names;
  for (const auto& [id, image] : model.images) names.push_back(image.name);
  fs::remove_all(dense);
  colmap.run(
      "dense_undistort", "image_undistorter",
      {"--image_path", o.image_dir.string(), "--input_path", sparse.string(), "--output_path",
       dense.string(), "--output_type", "COLMAP", "--max_image_size", undistorted_size(o)});
  undistort_masks(o, colmap, names);
  fit_cameras_to_images(dense, colmap);

  StereoResult result;
  const bool cuda = o.colmap_cuda ? *o.colmap_cuda : colmap_has_cuda(o.colmap);
  std::optional<colmap::StageTiming> own;
  if (cuda) {
    result.engine = "colmap-patch_match_stereo";
    colmap.run("dense_patch_match", "patch_match_stereo",
               {"--workspace_path", dense.string(), "--workspace_format", "COLMAP",
                "--PatchMatchStereo.geom_consistency", "true"});
  } else {
    result.engine = "cpu-patchmatch";
    const auto mvs_start = std::chrono::steady_clock::now();
    result.mvs = run_mvs(dense, o.mvs, progress);
    own = colmap::StageTiming{"dense_cpu_patchmatch", since(mvs_start), {}};
  }
  result.fused = dense / "fused.ply";
  colmap.run("dense_fusion", "stereo_fusion",
             {"--workspace_path", dense.string(), "--workspace_format", "COLMAP", "--input_type",
              "geometric", "--output_path", result.fused.string(), "--StereoFusion.num_threads",
              std::to_string(o.threads), "--StereoFusion.min_num_pixels",
              std::to_string(o.fusion_min_pixels)});
  result.cloud = cloud::read_ply_cloud(result.fused);
  if (result.cloud.empty()) {
    throw std::runtime_error("stereo_fusion fused no point (" + result.fused.string() +
                             " is empty): the depth maps do not agree between views");
  }
  result.stages = colmap.timings();
  if (own) result.stages.push_back(*own);
  return result;
}

}  // namespace mvs
