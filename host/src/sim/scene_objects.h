// Geometry of the scene's parts. Each mesh is in its own frame (Z up, mm), texture coordinates
// in texels (kTexelMm); objects stand on z = 0, centred on the Z axis.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <utility>
#include <vector>

#include "sim/scene.h"

namespace sim {

// The PLY mesh (Y up, as the Stanford bunny) turned Z up, scaled to `height_mm` and stood on
// z = 0; texture coordinates by box mapping. Throws std::runtime_error when unreadable.
Mesh make_bunny(const std::filesystem::path& ply, float height_mm);

// A vase 150 mm tall, closed by a lid.
Mesh make_vase();

// A box of the given size.
Mesh make_box(const Eigen::Vector3f& size_mm);

// A ball of `radius_mm` with a cap `cut_mm` high cut off flat, so that it stands on the cut.
Mesh make_ball(float radius_mm, float cut_mm);

// A smooth egg 100 mm tall (meant for the low-texture material).
Mesh make_egg();

// The platter: a disc of `radius_mm`, top face at z = 0, `thickness_mm` deep.
Mesh make_platter(float radius_mm, float thickness_mm);

// An open tube from z0 to z1.
Mesh make_cylinder(float radius_mm, float z0, float z1);

// A plane rectangle origin + s·edge_u + t·edge_v (s, t in [0, 1]) split into n × n quads;
// texture coordinates are the distances along the edges in texels times `uv_scale`.
Mesh make_rectangle(const Eigen::Vector3f& origin, const Eigen::Vector3f& edge_u,
                    const Eigen::Vector3f& edge_v, int n, float uv_scale);

// A surface of revolution about Z through the profile points (radius, z), with `segments`
// around; with `close_ends`, a disc closes each end whose radius is not zero.
Mesh make_revolution(const std::vector<std::pair<float, float>>& profile, int segments,
                     bool close_ends);

// Texture coordinates by box mapping: each triangle is projected on the axis plane its normal
// faces most, so the texture is fixed to the surface without a global parametrisation.
void box_map(Mesh& mesh);

}  // namespace sim
