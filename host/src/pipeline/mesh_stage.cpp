#include "pipeline/mesh_stage.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>

#include "cloud/ply.h"
#include "colmap/model.h"
#include "mesh/flat_bottom.h"
#include "mesh/mesh_export.h"
#include "mesh/simplify.h"
#include "mesh/texture_atlas.h"
#include "mesh/trim.h"
#include "mesh/vertex_colors.h"
#include "mesh/view_colors.h"

namespace pipeline {
namespace fs = std::filesystem;

namespace {

cloud::PointCloud in_frame(const cloud::PointCloud& cloud, const PlatterFrame& frame) {
  cloud::PointCloud out = cloud;
  for (Eigen::Vector3f& p : out.points) p = frame.to_frame(p);
  for (Eigen::Vector3f& n : out.normals) n = frame.rotation * n;
  return out;
}

// The dense workspace's views: each undistorted (pinhole) camera's projection from the mesh's
// frame, its undistorted image, and its dense mask when the workspace has masks/
// (image_undistorter wrote it under the image's own name, so maybe as a JPEG: thresholded at
// half). None without images.
struct DenseView {
  Eigen::Matrix<double, 3, 4> projection;
  cv::Mat image, mask;
};

std::vector<DenseView> dense_views(const fs::path& dense,
                                   const std::optional<PlatterFrame>& frame) {
  std::vector<DenseView> views;
  if (!fs::is_directory(dense / "images") || !colmap::has_binary_model(dense / "sparse")) {
    return views;
  }
  const bool masks = fs::is_directory(dense / "masks");
  Eigen::Matrix4d to_model = Eigen::Matrix4d::Identity();
  if (frame) {
    to_model.topLeftCorner<3, 3>() =
        double(frame->unit_mm) * frame->rotation.transpose().cast<double>();
    to_model.topRightCorner<3, 1>() = frame->origin.cast<double>();
  }
  const colmap::Model model = colmap::read_binary_model(dense / "sparse");
  for (const auto& [id, image] : model.images) {
    DenseView view;
    const fs::path photo = dense / "images" / image.name, mask = dense / "masks" / image.name;
    view.image = cv::imread(photo.string(), cv::IMREAD_COLOR);
    if (masks) {
      view.mask = cv::imread(mask.string(), cv::IMREAD_GRAYSCALE);
      if (!view.mask.empty()) view.mask = view.mask > 127;
    }
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    const cv::Size size(int(camera.width), int(camera.height));
    if (view.image.size() != size || (masks && view.mask.size() != size) ||
        camera.model != colmap::CameraModel::kPinhole) {
      throw std::runtime_error(photo.string() + (masks ? " or " + mask.string() : "") +
                               ": missing, or not the size of its pinhole camera");
    }
    Eigen::Matrix3d k;
    k << camera.params[0], 0, camera.params[2], 0, camera.params[1], camera.params[3], 0, 0, 1;
    Eigen::Matrix<double, 3, 4> pose;
    pose << image.rotation.toRotationMatrix(), image.translation;
    view.projection = k * pose * to_model;
    views.push_back(view);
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
  const std::vector<DenseView> views = dense_views(workspace / "dense", dense.frame);
  const cloud::TriangleMesh untrimmed = mesh::welded(surface.mesh);
  cloud::TriangleMesh print;
  if (options.trim) {
    std::vector<bool> cut = mesh::unsupported_vertices(
        untrimmed, oriented.points, options.unsupported_spacings * surface.spacing);
    result.unsupported_vertices = size_t(std::count(cut.begin(), cut.end(), true));
    std::vector<mesh::HullView> hull;
    for (const DenseView& view : views) {
      if (!view.mask.empty()) hull.push_back({view.projection, view.mask});
    }
    result.hull_views = hull.size();
    const std::vector<bool> outside =
        mesh::outside_visual_hull(untrimmed.vertices, hull, options.hull);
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
  if (!options.trim || result.trim_undone) {
    print = mesh::with_holes_closed(mesh::largest_component(untrimmed), &result.holes_closed);
  }
  if (dense.frame && !options.open_bottom) mesh::flatten_below_top(print);
  mesh::color_from_cloud(print, points);
  std::vector<mesh::ColorView> photos;
  for (const DenseView& view : views) photos.push_back({view.projection, view.image});
  if (options.colors_from_views) result.colored_from_views = mesh::color_from_views(print, photos);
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
  if (options.texture && !photos.empty()) {
    const mesh::TexturedMesh textured = mesh::texture_atlas(web, photos);
    result.textured_faces = textured.faces_from_views;
    result.atlas_size = {textured.atlas.cols, textured.atlas.rows};
    mesh::write_textured_glb(textured, result.glb, metres);
  } else {
    mesh::write_mesh(web, mesh::MeshFormat::kGlb, result.glb, metres);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pipeline
