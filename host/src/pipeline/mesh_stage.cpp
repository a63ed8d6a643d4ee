#include "pipeline/mesh_stage.h"

#include <chrono>

#include "cloud/ply.h"
#include "mesh/flat_bottom.h"
#include "mesh/mesh_export.h"
#include "mesh/simplify.h"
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
  cloud::TriangleMesh print = mesh::with_holes_closed(
      mesh::largest_component(mesh::welded(surface.mesh)), &result.holes_closed);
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
