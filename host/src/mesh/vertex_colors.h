// Colour per vertex from the cloud the mesh was made of: the inverse-distance mean of the nearest
// points' colours: for what no photograph shows well (view_colors.h colours the rest), and for a
// mesh without its views.
#pragma once

#include "cloud/point_cloud.h"

namespace mesh {

// Sets mesh.colors from `cloud`'s `k` nearest points; leaves them empty when the cloud has none.
void color_from_cloud(cloud::TriangleMesh& mesh, const cloud::PointCloud& cloud, size_t k = 4);

}  // namespace mesh
