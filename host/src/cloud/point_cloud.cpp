#include "cloud/point_cloud.h"

#include <stdexcept>

namespace cloud {

PointCloud PointCloud::select(const std::vector<uint8_t>& keep) const {
  if (keep.size() != points.size())
    throw std::invalid_argument("select: one flag per point needed");
  PointCloud out;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!keep[i]) continue;
    out.points.push_back(points[i]);
    if (has_normals()) out.normals.push_back(normals[i]);
    if (has_colors()) out.colors.push_back(colors[i]);
  }
  return out;
}

}  // namespace cloud
