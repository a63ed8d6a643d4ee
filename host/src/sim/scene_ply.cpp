#include "sim/scene_ply.h"

#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <stdexcept>

namespace sim {

Mesh read_ply_mesh(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("mesh " + path.string() + ": no such file");
  }
  pcl::PolygonMesh ply;
  if (pcl::io::loadPLYFile(path.string(), ply) != 0) {
    throw std::runtime_error("mesh " + path.string() + ": not a readable PLY file");
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(ply.cloud, cloud);
  Mesh mesh;
  mesh.positions.reserve(cloud.size());
  for (const auto& p : cloud) mesh.positions.emplace_back(p.x, p.y, p.z);
  const int n = static_cast<int>(mesh.positions.size());
  for (const auto& polygon : ply.polygons) {
    const auto& v = polygon.vertices;
    for (size_t k = 2; k < v.size(); ++k) {
      const Eigen::Vector3i tri(static_cast<int>(v[0]), static_cast<int>(v[k - 1]),
                                static_cast<int>(v[k]));
      if ((tri.array() < 0).any() || (tri.array() >= n).any()) {
        throw std::runtime_error("mesh " + path.string() + ": a face refers to a missing vertex");
      }
      mesh.triangles.push_back(tri);
    }
  }
  if (mesh.triangles.empty()) {
    throw std::runtime_error("mesh " + path.string() + ": no faces");
  }
  return mesh;
}

void write_ply_mesh(const Mesh& mesh, const std::filesystem::path& path) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) cloud.emplace_back(p.x(), p.y(), p.z());
  pcl::PolygonMesh ply;
  pcl::toPCLPointCloud2(cloud, ply.cloud);
  ply.polygons.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    pcl::Vertices face;
    face.vertices = {static_cast<pcl::index_t>(t.x()), static_cast<pcl::index_t>(t.y()),
                     static_cast<pcl::index_t>(t.z())};
    ply.polygons.push_back(face);
  }
  if (pcl::io::savePLYFileBinary(path.string(), ply) != 0) {
    throw std::runtime_error("mesh " + path.string() + ": cannot write");
  }
}

}  // namespace sim
