#include "sim/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/render_texture.h"

namespace sim {

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& p) const {
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

PinholeCamera PinholeCamera::resized(int new_width, int new_height) const {
  PinholeCamera c = *this;
  const double sx = double(new_width) / width, sy = double(new_height) / height;
  c.width = new_width;
  c.height = new_height;
  c.fx *= sx;
  c.cx *= sx;
  c.fy *= sy;
  c.cy *= sy;
  return c;
}

Eigen::Isometry3d turntable_camera_pose(double distance_mm, double height_mm,
                                        double look_at_height_mm) {
  const Eigen::Vector3d centre(0, -distance_mm, height_mm);
  const Eigen::Vector3d target(0, 0, look_at_height_mm);
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << x, y, z;
  pose.translation() = centre;
  return pose;
}

Eigen::Isometry3d world_from_platter(double angle_deg) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).matrix();
  return t;
}

Eigen::Isometry3d camera_from_platter(const PinholeCamera& camera, double angle_deg) {
  return camera.world_from_camera.inverse() * world_from_platter(angle_deg);
}

bool project_platter_point(const PinholeCamera& camera, double angle_deg,
                           const Eigen::Vector3d& p_platter, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d p = camera_from_platter(camera, angle_deg) * p_platter;
  if (p.z() <= 0) return false;
  *pixel = camera.project(p);
  return true;
}

namespace {

constexpr float kNearMm = 5;
constexpr int kBandRows = 16;

struct ClipVertex {
  Eigen::Vector3f p;  // camera frame
  Eigen::Vector2f uv;
  Eigen::Vector3f n;  // world frame
};

struct ScreenTriangle {
  Eigen::Vector2f xy[3];
  float inv_z[3];
  Eigen::Vector2f uv[3];
  Eigen::Vector3f n[3];
  float x_min, x_max, y_min, y_max;
  // Screen gradients (per pixel along x and y) of u/z, v/z and 1/z, which are affine on screen:
  // they give each pixel's footprint in texels.
  Eigen::Vector2f d_uvz_dx, d_uvz_dy;
  float d_iz_dx, d_iz_dy;
  int texture;
  Part part;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
  return {a.p + (b.p - a.p) * t, a.uv + (b.uv - a.uv) * t, a.n + (b.n - a.n) * t};
}

// Keeps the part of a triangle in front of the near plane: zero, one or two triangles.
int clip_near(const ClipVertex in[3], ClipVertex out[4]) {
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const ClipVertex& a = in[k];
    const ClipVertex& b = in[(k + 1) % 3];
    const bool a_in = a.p.z() >= kNearMm, b_in = b.p.z() >= kNearMm;
    if (a_in) out[n++] = a;
    if (a_in != b_in) out[n++] = lerp(a, b, (kNearMm - a.p.z()) / (b.p.z() - a.p.z()));
  }
  return n;
}

class TriangleSetup {
 public:
  TriangleSetup(const PinholeCamera& camera, std::vector<ScreenTriangle>& out)
      : camera_(camera), out_(out) {}

  void add_mesh(const Mesh& mesh, const Eigen::Isometry3f& camera_from_mesh,
                const Eigen::Matrix3f& world_from_mesh_rotation) {
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      ClipVertex v[3];
      for (int k = 0; k < 3; ++k) {
        const int i = mesh.triangles[t][k];
        v[k] = {camera_from_mesh * mesh.positions[i], mesh.corner_uv[3 * t + k],
                world_from_mesh_rotation * mesh.normals[i]};
      }
      // Seen from behind (its winding faces away from the camera): light the side we see.
      const Eigen::Vector3f g = (v[1].p - v[0].p).cross(v[2].p - v[0].p);
      if (g.dot(v[0].p) > 0) {
        for (auto& c : v) c.n = -c.n;
      }
      ClipVertex clipped[4];
      const int n = clip_near(v, clipped);
      for (int k = 2; k < n; ++k) emit(clipped[0], clipped[k - 1], clipped[k], mesh);
    }
  }

 private:
  void emit(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const Mesh& mesh) {
    ScreenTriangle s;
    const ClipVertex* v[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = v[k]->p;
      s.inv_z[k] = 1.0f / p.z();
      s.xy[k] = Eigen::Vector2f(float(camera_.fx * p.x() / p.z() + camera_.cx),
                                float(camera_.fy * p.y() / p.z() + camera_.cy));
      s.uv[k] = v[k]->uv;
      s.n[k] = v[k]->n;
    }
    const Eigen::Vector2f e1 = s.xy[1] - s.xy[0], e2 = s.xy[2] - s.xy[0];
    const float area2 = e1.x() * e2.y() - e1.y() * e2.x();
    if (std::abs(area2) < 1e-6f) return;
    if (area2 < 0) {  // one winding for the rasterizer
      std::swap(s.xy[1], s.xy[2]);
      std::swap(s.inv_z[1], s.inv_z[2]);
      std::swap(s.uv[1], s.uv[2]);
      std::swap(s.n[1], s.n[2]);
    }
    const Eigen::Vector2f d1 = s.xy[1] - s.xy[0], d2 = s.xy[2] - s.xy[0];
    const float det = d1.x() * d2.y() - d1.y() * d2.x();
    const Eigen::Vector2f uvz1 = s.uv[1] * s.inv_z[1] - s.uv[0] * s.inv_z[0];
    const Eigen::Vector2f uvz2 = s.uv[2] * s.inv_z[2] - s.uv[0] * s.inv_z[0];
    const float iz1 = s.inv_z[1] - s.inv_z[0], iz2 = s.inv_z[2] - s.inv_z[0];
    s.d_uvz_dx = (uvz1 * d2.y() - uvz2 * d1.y()) / det;
    s.d_uvz_dy = (uvz2 * d1.x() - uvz1 * d2.x()) / det;
    s.d_iz_dx = (iz1 * d2.y() - iz2 * d1.y()) / det;
    s.d_iz_dy = (iz2 * d1.x() - iz1 * d2.x()) / det;
    s.x_min = std::min({s.xy[0].x(), s.xy[1].x(), s.xy[2].x()});
    s.x_max = std::max({s.xy[0].x(), s.xy[1].x(), s.xy[2].x()});
    s.y_min = std::min({s.xy[0].y(), s.xy[1].y(), s.xy[2].y()});
    s.y_max = std::max({s.xy[0].y(), s.xy[1].y(), s.xy[2].y()});
    if (s.x_max < 0 || s.y_max < 0 || s.x_min > camera_.width || s.y_min > camera_.height) return;
    s.texture = mesh.texture;
    s.part = mesh.part;
    out_.push_back(s);
  }

  const PinholeCamera& camera_;
  std::vector<ScreenTriangle>& out_;
};

// Edge function of a→b at p: positive on the triangle's side.
inline double edge(const Eigen::Vector2f& a, const Eigen::Vector2f& b, double px, double py) {
  return (double(b.x()) - a.x()) * (py - a.y()) - (double(b.y()) - a.y()) * (px - a.x());
}

// Top-left rule: a pixel centre exactly on an edge belongs to one of the two triangles only.
inline bool owns_edge(const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const float dx = b.x() - a.x(), dy = b.y() - a.y();
  return dy < 0 || (dy == 0 && dx > 0);
}

struct BandBuffers {
  std::vector<float> inv_z;
  std::vector<int> tri;
  std::vector<float> l1, l2;  // screen-space barycentric weights of corners 1 and 2
};

// Columns [c_lo, c_hi] of the row at py that may hold pixel centres inside the triangle: the
// interval where its three edge functions are >= 0, widened by a pixel against rounding (the
// exact per-pixel test follows). False when the row misses the triangle.
inline bool row_span(const ScreenTriangle& s, double py, int* c_lo, int* c_hi) {
  double lo = *c_lo - 0.5, hi = *c_hi + 1.5;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2f& a = s.xy[(k + 1) % 3];
    const Eigen::Vector2f& b = s.xy[(k + 2) % 3];
    const double dx = double(b.x()) - a.x(), dy = double(b.y()) - a.y();
    const double rhs = dx * (py - a.y());  // edge >= 0  <=>  dy * (px - a.x) <= rhs
    if (dy > 0) {
      hi = std::min(hi, a.x() + rhs / dy);
    } else if (dy < 0) {
      lo = std::max(lo, a.x() + rhs / dy);
    } else if (rhs < 0) {
      return false;
    }
  }
  if (!(lo <= hi + 2)) return false;  // also keeps both finite (an edge with a tiny dy)
  *c_lo = std::max(*c_lo, int(std::ceil(lo - 0.5)) - 1);
  *c_hi = std::min(*c_hi, int(std::floor(hi - 0.5)) + 1);
  return *c_lo <= *c_hi;
}

void raster_band(const std::vector<ScreenTriangle>& tris, const std::vector<int>& band_tris,
                 Raster raster, int width, int row0, int row1, BandBuffers& b) {
  const size_t n = size_t(width) * (row1 - row0);
  b.inv_z.assign(n, 0.0f);
  b.tri.assign(n, -1);
  b.l1.resize(n);
  b.l2.resize(n);
  const bool spans = raster == Raster::kSpans;
  const size_t count = spans ? band_tris.size() : tris.size();
  for (size_t k = 0; k < count; ++k) {
    const int t = spans ? band_tris[k] : static_cast<int>(k);
    const ScreenTriangle& s = tris[t];
    // Pixel centres (col + 0.5, row + 0.5) inside the bounding box.
    const int r_lo = std::max(row0, int(std::ceil(s.y_min - 0.5f)));
    const int r_hi = std::min(row1 - 1, int(std::floor(s.y_max - 0.5f)));
    if (r_lo > r_hi) continue;
    const int box_lo = std::max(0, int(std::ceil(s.x_min - 0.5f)));
    const int box_hi = std::min(width - 1, int(std::floor(s.x_max - 0.5f)));
    if (box_lo > box_hi) continue;
    const double area = edge(s.xy[0], s.xy[1], s.xy[2].x(), s.xy[2].y());
    const bool own0 = owns_edge(s.xy[1], s.xy[2]), own1 = owns_edge(s.xy[2], s.xy[0]),
               own2 = owns_edge(s.xy[0], s.xy[1]);
    for (int r = r_lo; r <= r_hi; ++r) {
      const double py = r + 0.5;
      int c_lo = box_lo, c_hi = box_hi;
      if (spans && !row_span(s, py, &c_lo, &c_hi)) continue;
      for (int c = c_lo; c <= c_hi; ++c) {
        const double px = c + 0.5;
        const double w0 = edge(s.xy[1], s.xy[2], px, py);
        const double w1 = edge(s.xy[2], s.xy[0], px, py);
        const double w2 = edge(s.xy[0], s.xy[1], px, py);
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        if ((w0 == 0 && !own0) || (w1 == 0 && !own1) || (w2 == 0 && !own2)) continue;
        const float l1 = float(w1 / area), l2 = float(w2 / area), l0 = 1 - l1 - l2;
        const float inv_z = l0 * s.inv_z[0] + l1 * s.inv_z[1] + l2 * s.inv_z[2];
        const size_t i = size_t(r - row0) * width + c;
        if (inv_z <= b.inv_z[i]) continue;
        b.inv_z[i] = inv_z;
        b.tri[i] = t;
        b.l1[i] = l1;
        b.l2[i] = l2;
      }
    }
  }
}

void shade_band(const Scene& scene, const std::vector<const TextureMips*>& mips,
                const std::vector<ScreenTriangle>& tris, int width, int row0, int row1,
                const BandBuffers& b, RenderImage& out) {
  const Light& light = scene.light;
  for (int r = row0; r < row1; ++r) {
    auto* colour = out.colour.ptr<cv::Vec3f>(r);
    auto* label = out.labels.ptr<uint8_t>(r);
    auto* depth = out.depth.ptr<float>(r);
    for (int c = 0; c < width; ++c) {
      const size_t i = size_t(r - row0) * width + c;
      if (b.tri[i] < 0) continue;
      const ScreenTriangle& s = tris[b.tri[i]];
      // Perspective-correct weights: screen weights divided by depth, renormalised.
      const float inv_z = b.inv_z[i];
      const float w1 = b.l1[i] * s.inv_z[1] / inv_z, w2 = b.l2[i] * s.inv_z[2] / inv_z;
      const float w0 = 1 - w1 - w2;
      const Eigen::Vector2f uv = s.uv[0] * w0 + s.uv[1] * w1 + s.uv[2] * w2;
      const Eigen::Vector3f n = (s.n[0] * w0 + s.n[1] * w1 + s.n[2] * w2).normalized();
      const float shade = light.ambient + light.diffuse * std::max(0.0f, n.dot(light.to_light));
      // d(uv)/dx = (d(uv/z)/dx - uv d(1/z)/dx) * z, the same along y.
      const float footprint = std::sqrt(std::max((s.d_uvz_dx - uv * s.d_iz_dx).squaredNorm(),
                                                 (s.d_uvz_dy - uv * s.d_iz_dy).squaredNorm())) /
                              inv_z;
      const Eigen::Vector3f albedo = sample_footprint(*mips[s.texture], uv.x(), uv.y(), footprint);
      const Eigen::Vector3f rgb = albedo * shade;
      colour[c] = cv::Vec3f(rgb.x(), rgb.y(), rgb.z());
      label[c] = static_cast<uint8_t>(s.part);
      depth[c] = 1.0f / inv_z;
    }
  }
}

}  // namespace

RenderImage render(const Scene& scene, const PinholeCamera& camera, double platter_angle_deg,
                   Raster raster) {
  const Eigen::Isometry3d camera_from_world = camera.world_from_camera.inverse();
  const Eigen::Isometry3d world_from_turning = world_from_platter(platter_angle_deg);
  std::vector<ScreenTriangle> tris;
  TriangleSetup setup(camera, tris);
  for (const Mesh& m : scene.fixed) {
    setup.add_mesh(m, camera_from_world.cast<float>(), Eigen::Matrix3f::Identity());
  }
  for (const Mesh& m : scene.turning) {
    setup.add_mesh(m, (camera_from_world * world_from_turning).cast<float>(),
                   world_from_turning.linear().cast<float>());
  }

  // The scene's mip chains where they still belong to its textures, else built here.
  std::vector<TextureMips> built;
  built.reserve(scene.textures.size());
  std::vector<const TextureMips*> mips;
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const bool cached = i < scene.texture_mips.size() && !scene.texture_mips[i].empty() &&
                        scene.texture_mips[i][0].data == scene.textures[i].data;
    if (!cached) built.push_back(build_texture_mips(scene.textures[i]));
    mips.push_back(cached ? &scene.texture_mips[i] : &built.back());
  }

  RenderImage out;
  out.colour = cv::Mat(camera.height, camera.width, CV_32FC3, cv::Scalar::all(0));
  out.labels = cv::Mat(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  out.depth = cv::Mat(camera.height, camera.width, CV_32FC1, cv::Scalar(0));
  const int bands = (camera.height + kBandRows - 1) / kBandRows;
  // Each band's triangles, in scene order (so that equal depths resolve as in one list).
  std::vector<std::vector<int>> band_tris(raster == Raster::kSpans ? bands : 0);
  for (size_t t = 0; t < tris.size() && !band_tris.empty(); ++t) {
    const int lo = std::clamp(int(std::floor(tris[t].y_min - 0.5f)) / kBandRows, 0, bands - 1);
    const int hi = std::clamp(int(std::ceil(tris[t].y_max - 0.5f)) / kBandRows, 0, bands - 1);
    for (int band = lo; band <= hi; ++band) band_tris[band].push_back(static_cast<int>(t));
  }
  static const std::vector<int> none;
  tbb::parallel_for(tbb::blocked_range<int>(0, bands), [&](const tbb::blocked_range<int>& range) {
    BandBuffers buffers;
    for (int band = range.begin(); band < range.end(); ++band) {
      const int row0 = band * kBandRows, row1 = std::min(camera.height, row0 + kBandRows);
      raster_band(tris, band_tris.empty() ? none : band_tris[band], raster, camera.width, row0,
                  row1, buffers);
      shade_band(scene, mips, tris, camera.width, row0, row1, buffers, out);
    }
  });
  return out;
}

}  // namespace sim
