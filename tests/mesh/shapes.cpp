#include "shapes.h"

#include <cmath>
#include <random>

namespace mesh_test {

cloud::PointCloud sphere_cloud(float radius, const Eigen::Vector3f& centre, size_t points) {
  cloud::PointCloud cloud;
  const float golden = float(M_PI) * (3 - std::sqrt(5.0f));
  for (size_t i = 0; i < points; ++i) {  // a Fibonacci sphere: even spacing, no poles
    const float z = 1 - 2 * (float(i) + 0.5f) / float(points);
    const float r = std::sqrt(1 - z * z), a = golden * float(i);
    const Eigen::Vector3f n(r * std::cos(a), r * std::sin(a), z);
    cloud.points.push_back(centre + radius * n);
    cloud.normals.push_back(n);
    cloud.colors.push_back({uint8_t(128 + 127 * n.x()), uint8_t(128 + 127 * n.y()), 200});
  }
  return cloud;
}

cloud::PointCloud box_cloud(const Eigen::Vector3f& size, float spacing, bool bottom) {
  cloud::PointCloud cloud;
  const Eigen::Vector3f low(-size.x() / 2, -size.y() / 2, 0),
      high(size.x() / 2, size.y() / 2, size.z());
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      if (axis == 2 && side == 0 && !bottom) continue;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = side ? 1.0f : -1.0f;
      for (float a = low[u] + spacing / 2; a < high[u]; a += spacing) {
        for (float b = low[v] + spacing / 2; b < high[v]; b += spacing) {
          Eigen::Vector3f p;
          p[axis] = side ? high[axis] : low[axis];
          p[u] = a;
          p[v] = b;
          cloud.points.push_back(p);
          cloud.normals.push_back(n);
          cloud.colors.push_back({uint8_t(60 * axis), uint8_t(200 * side), 90});
        }
      }
    }
  }
  return cloud;
}

}  // namespace mesh_test
