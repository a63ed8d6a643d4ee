// Oriented clouds of shapes with known volume, for the mesh tests: points sampled on the
// surface with outward normals (and a colour per point), optionally without the face that a
// turntable's cameras never see.
#pragma once

#include "cloud/point_cloud.h"

namespace mesh_test {

// A sphere of `radius` centred at `centre`, `points` samples.
cloud::PointCloud sphere_cloud(float radius, const Eigen::Vector3f& centre, size_t points);

// A box `size` standing on z = 0, centred on the z axis, samples `spacing` apart on each face;
// without its bottom face when `bottom` is false.
cloud::PointCloud box_cloud(const Eigen::Vector3f& size, float spacing, bool bottom);

}  // namespace mesh_test
