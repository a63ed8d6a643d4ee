#include "mvs/patch_match.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "mvs/photo_consistency.h"
#include "util/stop_signal.h"

namespace mvs {
namespace {

// Counter-based random numbers: the same result for any thread count.
struct Random {
  uint64_t state;
  Random(unsigned seed, int x, int y, int iteration)
      : state((uint64_t(seed) << 48) ^ (uint64_t(uint32_t(x)) << 24) ^ uint64_t(uint32_t(y)) ^
              (uint64_t(uint32_t(iteration)) << 40)) {}
  uint64_t next() {  // splitmix64
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  float uniform() { return float(next() >> 40) / float(1 << 24); }  // [0, 1)
};

Eigen::Vector3f random_unit(Random& rng) {
  const float z = 2 * rng.uniform() - 1, a = 2 * float(M_PI) * rng.uniform();
  const float r = std::sqrt(std::max(0.0f, 1 - z * z));
  return {r * std::cos(a), r * std::sin(a), z};
}

// The normal flipped to face the camera, and tilted back when nearly edge-on.
Eigen::Vector3f facing(Eigen::Vector3f n, const Eigen::Vector3f& ray) {
  const Eigen::Vector3f view = ray.normalized();
  if (n.dot(view) > 0) n = -n;
  if (n.dot(view) > -0.1f) n = (n - 0.2f * view).normalized();
  return n;
}

// A random plane facing the camera, depth uniform in inverse depth.
Plane random_plane(Random& rng, const Eigen::Vector3f& ray, const DepthRange& range) {
  const float inv = 1 / range.max + rng.uniform() * (1 / range.min - 1 / range.max);
  return {1 / inv, facing(random_unit(rng), ray)};
}

// The depth where `ray` meets the plane through depth * from along `normal`; 0 when it does not
// meet it in front of the camera.
float depth_on_plane(const Plane& plane, const Eigen::Vector3f& from, const Eigen::Vector3f& ray) {
  const float along = plane.normal.dot(ray);
  if (!(along < 0)) return 0;
  return std::max(0.0f, plane.depth * plane.normal.dot(from) / along);
}

// One pyramid level: each pixel's best plane so far and its cost.
struct Level {
  const View* view;
  std::unique_ptr<PhotoConsistency> score;
  std::vector<Plane> plane;
  std::vector<float> cost, sum, spread;
  // kMatched: inside the mask, the image border and textured; kPlatter: sees only the platter,
  // holds its plane for the neighbours and is not matched.
  std::vector<uint8_t> active;
};
constexpr uint8_t kMatched = 1, kPlatter = 2;

class Solver {
 public:
  Solver(const DepthRange& range, const PatchMatchOptions& options, const PlatterRegion* platter)
      : range_(range), options_(options), platter_(platter) {}

  // Level `index` of the pyramid: pixels start from `coarse`'s planes where it has them.
  void init(Level& level, const std::vector<const View*>& sources, const Level* coarse,
            int index) const {
    const View& view = *level.view;
    const int w = view.width(), h = view.height(), border = options_.window_radius;
    level.score = std::make_unique<PhotoConsistency>(view, sources, options_.window_radius,
                                                     options_.window_step, options_.min_texture);
    const size_t n = size_t(w) * size_t(h);
    level.plane.assign(n, {0, Eigen::Vector3f(0, 0, -1)});
    level.cost.assign(n, PhotoConsistency::kNoMatch);
    level.sum.assign(n, 0);
    level.spread.assign(n, 0);
    level.active.assign(n, 0);
    const cv::Mat platter = platter_ ? platter_only_depth(view, *platter_) : cv::Mat();
    const Eigen::Vector3f platter_normal =
        platter_ ? Eigen::Vector3f(view.R * platter_->up) : Eigen::Vector3f::Zero();
    tbb::parallel_for(border, h - border, [&](int y) {
      for (int x = border; x < w - border; ++x) {
        const size_t i = size_t(y) * w + x;
        if (!view.mask.empty() && !view.mask.at<uint8_t>(y, x)) continue;
        const Eigen::Vector3f ray = level.score->ray(x, y);
        if (!platter.empty() && platter.at<float>(y, x) > 0) {
          level.active[i] = kPlatter;
          level.plane[i] = {platter.at<float>(y, x), facing(platter_normal, ray)};
          level.cost[i] = 0;
          continue;
        }
        if (!level.score->window_stats(x, y, &level.sum[i], &level.spread[i])) continue;
        level.active[i] = kMatched;
        Random rng(options_.seed, x, y, -1 - index);
        level.plane[i] = random_plane(rng, ray, range_);
        if (coarse) {
          const int cx = std::min(x / 2, coarse->view->width() - 1);
          const int cy = std::min(y / 2, coarse->view->height() - 1);
          const size_t j = size_t(cy) * coarse->view->width() + cx;
          if (coarse->active[j] && coarse->cost[j] < PhotoConsistency::kNoMatch) {
            const Plane& p = coarse->plane[j];
            const float d = depth_on_plane(p, coarse->score->ray(cx, cy), ray);
            if (d > 0) level.plane[i] = {d, p.normal};
          }
        }
        level.cost[i] = level.score->cost(x, y, level.plane[i], level.sum[i], level.spread[i]);
      }
    });
  }

  // A red-black sweep: propagation from 8 neighbours, then random refinement around the best.
  // `step` scales the refinement; `restart` adds a wholly random plane.
  void sweep(Level& level, int colour, int iteration, float step, bool restart) const {
    // Neighbours at odd offsets have the other colour, so a half-sweep reads only settled pixels.
    static const int kNeighbours[8][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1},
                                          {-5, 0}, {5, 0}, {0, -5}, {0, 5}};
    const View& view = *level.view;
    const int w = view.width(), h = view.height(), border = options_.window_radius;
    const PhotoConsistency& score = *level.score;
    tbb::parallel_for(border, h - border, [&](int y) {
      for (int x = border + ((y + colour) & 1); x < w - border; x += 2) {
        const size_t i = size_t(y) * w + x;
        if (level.active[i] != kMatched) continue;
        const Eigen::Vector3f ray = score.ray(x, y);
        Plane best = level.plane[i];
        float best_cost = level.cost[i];
        auto consider = [&](const Plane& candidate) {
          if (!(candidate.depth > 0.5f * range_.min && candidate.depth < 2 * range_.max)) return;
          // A plane the same as the best one scores the same: adjacent pixels often share one.
          if (std::abs(candidate.depth - best.depth) < 1e-5f * best.depth &&
              candidate.normal.dot(best.normal) > 1 - 1e-7f) {
            return;
          }
          const float c = score.cost(x, y, candidate, level.sum[i], level.spread[i], best_cost);
          if (c < best_cost) {
            best_cost = c;
            best = candidate;
          }
        };
        for (const auto& o : kNeighbours) {
          const int nx = x + o[0], ny = y + o[1];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const size_t j = size_t(ny) * w + nx;
          if (!level.active[j] || !(level.cost[j] < PhotoConsistency::kNoMatch)) continue;
          // The neighbour's plane, not just its depth: slanted surfaces propagate correctly.
          const Plane& p = level.plane[j];
          consider({depth_on_plane(p, score.ray(nx, ny), ray), p.normal});
        }
        Random rng(options_.seed, x, y, iteration);
        const float d = best.depth * (1 + 0.25f * step * (2 * rng.uniform() - 1));
        const Eigen::Vector3f n =
            facing((best.normal + 0.5f * step * random_unit(rng)).normalized(), ray);
        const Plane current = best;
        consider({d, current.normal});
        consider({current.depth, n});
        consider({d, n});
        if (restart) consider(random_plane(rng, ray, range_));
        level.plane[i] = best;
        level.cost[i] = best_cost;
      }
    });
  }

 private:
  DepthRange range_;
  PatchMatchOptions options_;
  const PlatterRegion* platter_;
};

DepthNormalMap to_maps(const Level& level, float max_cost) {
  const int w = level.view->width(), h = level.view->height();
  DepthNormalMap out;
  out.depth = cv::Mat::zeros(h, w, CV_32F);
  out.normal = cv::Mat::zeros(h, w, CV_32FC3);
  out.cost = cv::Mat(h, w, CV_32F, cv::Scalar(PhotoConsistency::kNoMatch));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      out.platter_pixels += level.active[i] == kPlatter;
      if (level.active[i] != kMatched) continue;
      out.cost.at<float>(y, x) = level.cost[i];
      if (level.cost[i] > max_cost) continue;
      out.depth.at<float>(y, x) = level.plane[i].depth;
      const Eigen::Vector3f& n = level.plane[i].normal;
      out.normal.at<cv::Vec3f>(y, x) = cv::Vec3f(n.x(), n.y(), n.z());
    }
  }
  return out;
}

}  // namespace

DepthNormalMap patch_match(const View& ref, const std::vector<const View*>& sources,
                           const DepthRange& range, const PatchMatchOptions& options,
                           const PlatterRegion* platter) {
  // The pyramid: level 0 is the input, each further level half the size of the one before.
  int levels = 1;
  const int longest = std::max(ref.width(), ref.height());
  while (options.coarsest_size > 0 && (longest >> levels) >= options.coarsest_size) ++levels;
  std::vector<std::vector<View>> shrunk(size_t(levels - 1));  // [level - 1][0: ref, 1...: sources]
  for (int l = 1; l < levels; ++l) {
    const View& finer_ref = l == 1 ? ref : shrunk[l - 2][0];
    shrunk[l - 1].push_back(half_size(finer_ref));
    for (size_t s = 0; s < sources.size(); ++s) {
      shrunk[l - 1].push_back(half_size(l == 1 ? *sources[s] : shrunk[l - 2][s + 1]));
    }
  }
  const Solver solver(range, options, platter);
  // Refinement steps halve with every sweep, on from the coarse level to the finer ones.
  float step = 1;
  int sweep_index = 0;
  std::unique_ptr<Level> coarse;
  for (int l = levels - 1; l >= 0; --l) {
    auto level = std::make_unique<Level>();
    std::vector<const View*> partners;
    if (l == 0) {
      level->view = &ref;
      partners = sources;
    } else {
      level->view = &shrunk[l - 1][0];
      for (size_t s = 1; s < shrunk[l - 1].size(); ++s) partners.push_back(&shrunk[l - 1][s]);
    }
    solver.init(*level, partners, coarse.get(), l);
    const bool coarsest = l == levels - 1;
    const int sweeps = coarsest ? options.iterations : options.fine_iterations;
    for (int it = 0; it < sweeps; ++it, ++sweep_index, step *= 0.5f) {
      util::throw_if_stopped();  // Ctrl-C within one sweep, not after the whole view
      for (int colour = 0; colour < 2; ++colour) {
        solver.sweep(*level, colour, sweep_index, step, coarsest && it < 2);
      }
    }
    coarse = std::move(level);
  }
  return to_maps(*coarse, options.max_cost);
}

}  // namespace mvs
