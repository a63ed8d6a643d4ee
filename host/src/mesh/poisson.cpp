#include "mesh/poisson.h"

#include <pcl/conversions.h>
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cloud/neighbors.h"

#ifdef __SANITIZE_ADDRESS__
#include <sanitizer/lsan_interface.h>
#endif

namespace mesh {
namespace {

// PCL's Poisson prints its marching cubes' diagnostics ("Vertex pair not in list") on stdout,
// where scanhost's own output goes: stdout points at /dev/null while it runs.
class QuietStdout {
 public:
  QuietStdout() {
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, STDOUT_FILENO);
      ::close(saved_);
    }
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

double point_spacing(const cloud::PointCloud& cloud, size_t sample) {
  if (cloud.size() < 2) throw std::invalid_argument("point spacing of fewer than 2 points");
  const cloud::NeighborIndex index(cloud.points);
  const size_t step = std::max<size_t>(1, cloud.size() / sample);
  std::vector<float> nearest;
  std::vector<uint32_t> indices;
  std::vector<float> squared;
  for (size_t i = 0; i < cloud.size(); i += step) {
    index.knn(cloud.points[i], 2, indices, squared);
    if (squared.size() == 2) nearest.push_back(std::sqrt(squared[1]));
  }
  std::nth_element(nearest.begin(), nearest.begin() + long(nearest.size() / 2), nearest.end());
  return nearest[nearest.size() / 2];
}

PoissonResult poisson_surface(const cloud::PointCloud& cloud, const PoissonOptions& options) {
  if (!cloud.has_normals()) throw std::invalid_argument("Poisson needs a cloud with normals");
  if (cloud.size() < 100) {
    throw std::invalid_argument("Poisson needs at least 100 points, the cloud has " +
                                std::to_string(cloud.size()));
  }
  Eigen::Vector3f low = cloud.points[0], high = cloud.points[0];
  for (const Eigen::Vector3f& p : cloud.points) low = low.cwiseMin(p), high = high.cwiseMax(p);
  const double extent = (high - low).maxCoeff();
  PoissonResult result;
  result.spacing = point_spacing(cloud);
  if (!(extent > 0) || !(result.spacing > 0)) {
    throw std::invalid_argument("Poisson: the cloud's points coincide");
  }
  result.depth = options.depth;
  if (result.depth <= 0) {
    const double cells = options.scale * extent / (options.cell_per_spacing * result.spacing);
    result.depth =
        std::clamp(int(std::ceil(std::log2(cells))), options.min_depth, options.max_depth);
  }

  pcl::PointCloud<pcl::PointNormal>::Ptr input(new pcl::PointCloud<pcl::PointNormal>);
  input->reserve(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = cloud.points[i];
    p.getNormalVector3fMap() = cloud.normals[i];
    input->push_back(p);
  }
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(result.depth);
  poisson.setPointWeight(float(options.point_weight));
  poisson.setSamplesPerNode(float(options.samples_per_node));
  poisson.setScale(float(options.scale));
  poisson.setManifold(true);
  poisson.setOutputPolygons(false);
  poisson.setThreads(options.threads);
  poisson.setInputCloud(input);
  // Into a PolygonMesh: its vertices are a byte blob, so no Eigen-aligned buffer that PCL's
  // library allocated is freed here, built with other alignment settings (ASan catches that).
  pcl::PolygonMesh surface;
  {
    const QuietStdout quiet;
#ifdef __SANITIZE_ADDRESS__
    // PCL 1.13's Poisson never frees its B-spline dot tables (BSplineData::setDotTables): not
    // ours to fix, and LeakSanitizer would fail every run that meshes.
    const __lsan::ScopedDisabler pcl_leaks;
#endif
    poisson.reconstruct(surface);
  }
  if (surface.polygons.empty()) throw std::runtime_error("Poisson returned no surface");
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(surface.cloud, vertices);
  for (const pcl::PointXYZ& v : vertices) result.mesh.vertices.push_back(v.getVector3fMap());
  for (const pcl::Vertices& polygon : surface.polygons) {
    const pcl::Indices& v = polygon.vertices;
    for (size_t k = 2; k < v.size(); ++k) {  // triangles already; a fan for anything larger
      result.mesh.triangles.emplace_back(int(v[0]), int(v[k - 1]), int(v[k]));
    }
  }
  return result;
}

}  // namespace mesh
