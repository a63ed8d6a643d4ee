#include "mvs/patch_match.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace mvs {
namespace {

// Counter-based random numbers: the same result for any thread count.
struct Random {
  uint64_t state;
  Random(unsigned seed, int x, int y, int iteration)
      : state((uint64_t(seed) << 48) ^ (uint64_t(uint32_t(x)) << 24) ^ uint64_t(uint32_t(y)) ^
              (uint64_t(iteration) << 40)) {}
  uint64_t next() {  // splitmix64
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  float uniform() { return float(next() >> 40) / float(1 << 24); }  // [0, 1)
};

struct Hypothesis {
  float depth;
  Eigen::Vector3f normal;
};

// Each source's relative pose and intrinsics, ready for homographies.
struct Source {
  const View* view;
  Eigen::Matrix3f KR;   // K_s R_rs K_r^-1
  Eigen::Vector3f Kt;   // K_s t_rs
};

float bilinear(const cv::Mat& image, float x, float y) {
  const int x0 = int(x), y0 = int(y);
  const float fx = x - float(x0), fy = y - float(y0);
  const float* r0 = image.ptr<float>(y0) + x0;
  const float* r1 = image.ptr<float>(y0 + 1) + x0;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

class Matcher {
 public:
  Matcher(const View& ref, const std::vector<const View*>& sources, const DepthRange& range,
          const PatchMatchOptions& options)
      : ref_(ref), range_(range), options_(options), K_inv_(ref.K.inverse()) {
    for (const View* s : sources) {
      const Eigen::Matrix3f R = s->R * ref.R.transpose();
      const Eigen::Vector3f t = s->t - R * ref.t;
      sources_.push_back({s, s->K * R * K_inv_, s->K * t});
    }
    for (int dy = -options.window_radius; dy <= options.window_radius; dy += options.window_step) {
      for (int dx = -options.window_radius; dx <= options.window_radius;
           dx += options.window_step) {
        offsets_.emplace_back(dx, dy);
      }
    }
  }

  Eigen::Vector3f ray(int x, int y) const { return K_inv_ * Eigen::Vector3f(float(x), float(y), 1); }

  // A random plane facing the camera, depth uniform in inverse depth.
  Hypothesis random_hypothesis(Random& rng, const Eigen::Vector3f& ray) const {
    const float inv = 1 / range_.max + rng.uniform() * (1 / range_.min - 1 / range_.max);
    return {1 / inv, facing(random_unit(rng), ray)};
  }

  static Eigen::Vector3f random_unit(Random& rng) {
    const float z = 2 * rng.uniform() - 1, a = 2 * float(M_PI) * rng.uniform();
    const float r = std::sqrt(std::max(0.0f, 1 - z * z));
    return {r * std::cos(a), r * std::sin(a), z};
  }

  // The normal flipped to face the camera, and tilted back when nearly edge-on.
  static Eigen::Vector3f facing(Eigen::Vector3f n, const Eigen::Vector3f& ray) {
    const Eigen::Vector3f view = ray.normalized();
    if (n.dot(view) > 0) n = -n;
    if (n.dot(view) > -0.1f) n = (n - 0.2f * view).normalized();
    return n;
  }

  // Aggregated 1 - NCC of the plane at (x, y) over the best half of the sources; 2: no match.
  // The window loop is plain float arithmetic: unoptimised (Debug) Eigen would be 30x slower.
  float cost(int x, int y, const Hypothesis& h) const {
    const Eigen::Vector3f ray_xy = ray(x, y);
    const float dp = h.normal.dot(h.depth * ray_xy);
    if (!(dp < 0) || !(h.depth > 0)) return 2;
    const Eigen::RowVector3f plane = h.normal.transpose() * K_inv_ / dp;
    std::array<float, 16> costs;
    size_t count = 0;
    const float n_ref = float(offsets_.size());
    for (const Source& s : sources_) {
      if (count == costs.size()) break;
      const Eigen::Matrix3f H = s.KR + s.Kt * plane;
      const float h0 = H(0, 0), h1 = H(0, 1), h3 = H(1, 0), h4 = H(1, 1), h6 = H(2, 0),
                  h7 = H(2, 1);
      const float bx = h0 * x + h1 * y + H(0, 2), by = h3 * x + h4 * y + H(1, 2),
                  bz = h6 * x + h7 * y + H(2, 2);
      const cv::Mat& image = s.view->gray;
      const float max_x = float(image.cols - 1), max_y = float(image.rows - 1);
      float sr = 0, ss = 0, srr = 0, sss = 0, srs = 0;
      bool inside = true;
      for (const auto& [dx, dy] : offsets_) {
        const float qz = bz + dx * h6 + dy * h7;
        if (qz <= 0) { inside = false; break; }
        const float u = (bx + dx * h0 + dy * h1) / qz, v = (by + dx * h3 + dy * h4) / qz;
        if (!(u >= 0 && v >= 0 && u < max_x && v < max_y)) { inside = false; break; }
        const float a = ref_.gray.ptr<float>(y + dy)[x + dx], b = bilinear(image, u, v);
        sr += a; ss += b; srr += a * a; sss += b * b; srs += a * b;
      }
      float c = 2;
      if (inside) {
        const float var_r = srr - sr * sr / n_ref, var_s = sss - ss * ss / n_ref;
        if (var_s > options_.min_texture * n_ref && var_r > 0) {
          c = 1 - (srs - sr * ss / n_ref) / std::sqrt(var_r * var_s);
        }
      }
      costs[count++] = c;
    }
    if (count == 0) return 2;
    const size_t best = (count + 1) / 2;
    std::partial_sort(costs.begin(), costs.begin() + best, costs.begin() + count);
    float sum = 0;
    for (size_t i = 0; i < best; ++i) sum += costs[i];
    return sum / float(best);
  }

  // The window's grey variance, to skip flat or unmatched pixels.
  float ref_variance(int x, int y) const {
    float s = 0, ss = 0;
    for (const auto& [dx, dy] : offsets_) {
      const float a = ref_.gray.at<float>(y + dy, x + dx);
      s += a;
      ss += a * a;
    }
    const float n = float(offsets_.size());
    return (ss - s * s / n) / n;
  }

 private:
  const View& ref_;
  DepthRange range_;
  PatchMatchOptions options_;
  Eigen::Matrix3f K_inv_;
  std::vector<Source> sources_;
  std::vector<std::pair<int, int>> offsets_;
};

}  // namespace

DepthNormalMap patch_match(const View& ref, const std::vector<const View*>& sources,
                           const DepthRange& range, const PatchMatchOptions& options) {
  const int w = ref.width(), h = ref.height(), border = options.window_radius;
  const Matcher matcher(ref, sources, range, options);
  std::vector<Hypothesis> state(size_t(w) * h, {0, Eigen::Vector3f(0, 0, -1)});
  std::vector<float> cost(size_t(w) * h, 2);
  std::vector<uint8_t> active(size_t(w) * h, 0);
  tbb::parallel_for(border, h - border, [&](int y) {
    for (int x = border; x < w - border; ++x) {
      const size_t i = size_t(y) * w + x;
      if (!ref.mask.empty() && !ref.mask.at<uint8_t>(y, x)) continue;
      if (matcher.ref_variance(x, y) < options.min_texture) continue;
      active[i] = 1;
      Random rng(options.seed, x, y, -1);
      state[i] = matcher.random_hypothesis(rng, matcher.ray(x, y));
      cost[i] = matcher.cost(x, y, state[i]);
    }
  });
  // Neighbours at odd offsets have the other colour, so a half-sweep reads only settled pixels.
  static const int kNeighbours[8][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1},
                                         {-5, 0}, {5, 0}, {0, -5}, {0, 5}};
  for (int it = 0; it < options.iterations; ++it) {
    const float depth_step = 0.25f * std::pow(0.5f, float(it));
    const float normal_step = 0.5f * std::pow(0.5f, float(it));
    for (int colour = 0; colour < 2; ++colour) {
      tbb::parallel_for(border, h - border, [&](int y) {
        for (int x = border + ((y + colour) & 1); x < w - border; x += 2) {
          const size_t i = size_t(y) * w + x;
          if (!active[i]) continue;
          Hypothesis best = state[i];
          float best_cost = cost[i];
          auto consider = [&](const Hypothesis& candidate) {
            const float c = matcher.cost(x, y, candidate);
            if (c < best_cost) {
              best_cost = c;
              best = candidate;
            }
          };
          for (const auto& o : kNeighbours) {
            const int nx = x + o[0], ny = y + o[1];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const size_t j = size_t(ny) * w + nx;
            if (active[j] && cost[j] < 2) consider(state[j]);
          }
          Random rng(options.seed, x, y, it);
          const Eigen::Vector3f ray = matcher.ray(x, y);
          const float d = best.depth * (1 + depth_step * (2 * rng.uniform() - 1));
          const Eigen::Vector3f n = Matcher::facing(
              (best.normal + normal_step * Matcher::random_unit(rng)).normalized(), ray);
          const Hypothesis current = best;
          consider({d, current.normal});
          consider({current.depth, n});
          consider({d, n});
          if (it < 2) consider(matcher.random_hypothesis(rng, ray));
          state[i] = best;
          cost[i] = best_cost;
        }
      });
    }
  }
  DepthNormalMap out;
  out.depth = cv::Mat::zeros(h, w, CV_32F);
  out.normal = cv::Mat::zeros(h, w, CV_32FC3);
  out.cost = cv::Mat(h, w, CV_32F, cv::Scalar(2));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      out.cost.at<float>(y, x) = cost[i];
      if (!active[i] || cost[i] > options.max_cost) continue;
      out.depth.at<float>(y, x) = state[i].depth;
      const Eigen::Vector3f& n = state[i].normal;
      out.normal.at<cv::Vec3f>(y, x) = cv::Vec3f(n.x(), n.y(), n.z());
    }
  }
  return out;
}

}  // namespace mvs
