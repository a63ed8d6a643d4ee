// A lighter copy of the mesh for the web and the report (meshoptimizer's topology-preserving edge
// collapse), while the print mesh keeps every triangle.
#pragma once

#include "cloud/point_cloud.h"

namespace mesh {

// At most `max_triangles` triangles (the mesh itself when it has no more), colours kept.
cloud::TriangleMesh simplified(const cloud::TriangleMesh& mesh, size_t max_triangles);

}  // namespace mesh
