#include "pipeline/mesh_stage.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>

#include "cloud/ply.h"
#include "colmap/model.h"
#include "mesh/flat_bottom.h"
#include "mesh/mesh_export.h"
#include "mesh/simplify.h"
#include "mesh/trim.h"
#include "mesh/vertex_colors.h"

namespace pipeline {
namespace fs = std::filesystem;

namespace {

cloud::PointCloud in_frame(const cloud::PointCloud& cloud, const PlatterFrame& frame) {
  cloud::PointCloud out = cloud;
  for (Eigen::Vector3f& p : out.points) p = frame.to_frame(p);
  for (Eigen::Vector3f& n : out.normals) n = frame.rotation * n;
  return out;
}

// The dense workspace's views as the visual hull needs them: each undistorted (pinhole) camera's
// projection from the mesh's frame, and its undistorted dense mask (image_undistorter wrote it
// under the image's own name, so maybe as a JPEG: thresholded at half). None without masks.
std::vector<mesh::HullView> hull_views(const fs::path& dense,
                                       const std::optional<PlatterFrame>& frame) {
  std::vector<mesh::HullView> views;
  if (!fs::is_directory(dense / "masks") || !colmap::has_binary_model(dense / "sparse")) {
    return views;
  }
  Eigen::Matrix4d to_model = Eigen::Matrix4d::Identity();
  if (frame) {
    to_model.topLeftCorner<3, 3>() =
        double(frame->unit_mm) * frame->rotation.transpose().cast<double>();
    to_model.topRightCorner<3, 1>() = frame->origin.cast<double>();
  }
  const colmap::Model model = colmap::read_binary_model(dense / "sparse");
  for (const auto& [id, image] : model.images) {
    const fs::path path = dense / "masks" / image.name;
    const cv::Mat mask = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    if (mask.empty() || camera.model != colmap::CameraModel::kPinhole ||
        uint64_t(mask.cols) != camera.width || uint64_t(mask.rows) != camera.height) {
      throw std::runtime_error(path.string() + ": missing, or not the size of its pinhole camera");
    }
    Eigen::Matrix3d k;
    k << camera.params[0], 0, camera.params[2], 0, camera.params[1], camera.params[3], 0, 0, 1;
    Eigen::Matrix<double, 3, 4> pose;
    pose << image.rotation.toRotationMatrix(), image.translation;
    views.push_back({k * pose * to_model, mask > 127});
  }
  return views;
}

}  // namespace

MeshResult run_mesh_stage(const DenseResult& dense, const fs::path& workspace,
                          const MeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MeshResult result;
  const cloud::PointCloud read = cloud::read_ply_cloud(dense.cloud);
  const cloud::PointCloud points = dense.frame ? in_frame(read, *dense.frame) : read;
  result.units = dense.frame ? "mm" : "model units";

  cloud::PointCloud oriented;  // what Poisson sees: the cloud and the bottom, no colours
  oriented.points = points.points;
  oriented.normals = points.normals;
  if (dense.frame && !options.open_bottom && points.has_normals()) {
    const cloud::PointCloud bottom =
        mesh::bottom_support(points, mesh::point_spacing(points), mesh::FlatBottomOptions());
    result.bottom_points = bottom.size();
    oriented.points.insert(oriented.points.end(), bottom.points.begin(), bottom.points.end());
    oriented.normals.insert(oriented.normals.end(), bottom.normals.begin(), bottom.normals.end());
  }
  mesh::PoissonResult surface = mesh::poisson_surface(oriented, options.poisson);
  result.depth = surface.depth;
  result.spacing = surface.spacing;
  const cloud::TriangleMesh untrimmed = mesh::welded(surface.mesh);
  cloud::TriangleMesh print =
      mesh::with_holes_closed(mesh::largest_component(untrimmed), &result.holes_closed);
  if (options.trim) {
    std::vector<bool> cut = mesh::unsupported_vertices(
        untrimmed, oriented.points, options.unsupported_spacings * surface.spacing);
    result.unsupported_vertices = size_t(std::count(cut.begin(), cut.end(), true));
    const std::vector<mesh::HullView> views = hull_views(workspace / "dense", dense.frame);
    result.hull_views = views.size();
    const std::vector<bool> outside =
        mesh::outside_visual_hull(untrimmed.vertices, views, options.hull);
    result.outside_hull_vertices = size_t(std::count(outside.begin(), outside.end(), true));
    for (size_t i = 0; i < cut.size(); ++i) cut[i] = cut[i] || outside[i];
    size_t holes = 0;
    const cloud::TriangleMesh trimmed = mesh::with_holes_closed(
        mesh::largest_component(mesh::without_vertices(untrimmed, cut)), &holes);
    // A printer needs a closed surface more than a tight one: a trim that leaves it open (or
    // nothing at all) is undone, and said so.
    if (mesh::topology(trimmed).watertight()) {
      print = trimmed;
      result.holes_closed = holes;
    } else {
      result.trim_undone = true;
    }
  }
  if (dense.frame && !options.open_bottom) mesh::flatten_below_top(print);
  mesh::color_from_cloud(print, points);
  result.topology = mesh::topology(print);

  const double metres = dense.frame ? 0.001 : 1.0;
  result.stl = workspace / "mesh.stl";
  result.obj = workspace / "mesh.obj";
  result.ply = workspace / "mesh.ply";
  result.glb = workspace / "mesh.glb";
  mesh::write_mesh(print, mesh::MeshFormat::kStl, result.stl);
  mesh::write_mesh(print, mesh::MeshFormat::kObj, result.obj);
  mesh::write_mesh(print, mesh::MeshFormat::kPly, result.ply);
  const cloud::TriangleMesh web = mesh::simplified(print, options.web_triangles);
  result.web_triangles = web.triangles.size();
  mesh::write_mesh(web, mesh::MeshFormat::kGlb, result.glb, metres);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pipeline
