#include "mvs/mvs.h"

#include <chrono>
#include <cstdio>

#include "mvs/depth_map_io.h"
#include "mvs/tie_points.h"
#include "util/stop_signal.h"

namespace mvs {
namespace fs = std::filesystem;

namespace {

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void write_maps(const fs::path& root, const std::string& name, const char* kind,
                const DepthNormalMap& map) {
  const fs::path depth = root / "stereo" / "depth_maps" / (name + "." + kind + ".bin");
  const fs::path normal = root / "stereo" / "normal_maps" / (name + "." + kind + ".bin");
  fs::create_directories(depth.parent_path());
  fs::create_directories(normal.parent_path());
  write_colmap_array(map.depth, depth);
  write_colmap_array(map.normal, normal);
}

}  // namespace

MvsSummary run_mvs(const fs::path& dense_root, const MvsOptions& options,
                   const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const Workspace ws = load_workspace(dense_root);
  const auto sources = select_sources(ws, options.selection);
  std::vector<DepthNormalMap> maps(ws.views.size());
  double match_seconds = 0;
  for (size_t v = 0; v < ws.views.size(); ++v) {
    util::throw_if_stopped();
    const auto view_start = std::chrono::steady_clock::now();
    std::vector<const View*> partners;
    for (size_t s : sources[v]) partners.push_back(&ws.views[s]);
    if (partners.empty()) {
      maps[v] = {cv::Mat::zeros(ws.views[v].gray.size(), CV_32F),
                 cv::Mat::zeros(ws.views[v].gray.size(), CV_32FC3), cv::Mat()};
    } else {
      maps[v] = patch_match(ws.views[v], partners, depth_range(ws, v), options.patch_match,
                            options.platter ? &*options.platter : nullptr);
    }
    write_maps(dense_root, ws.views[v].name, "photometric", maps[v]);
    const double seconds = since(view_start);
    match_seconds += seconds;
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof line, "mvs: view %zu/%zu %s, %zu sources, %d depths, %.1f s",
                    v + 1, ws.views.size(), ws.views[v].name.c_str(), partners.size(),
                    cv::countNonZero(maps[v].depth), seconds);
      progress(line);
    }
  }
  const auto filtered = geometric_filter(ws.views, maps, sources, options.consistency);
  MvsSummary summary;
  for (const DepthNormalMap& map : maps) summary.platter_pixels += map.platter_pixels;
  for (size_t v = 0; v < ws.views.size(); ++v) {
    write_maps(dense_root, ws.views[v].name, "geometric", filtered[v]);
    summary.depth_pixels += size_t(cv::countNonZero(filtered[v].depth));
  }
  if (ws.points.empty()) {
    const size_t ties = write_tie_points(ws, filtered, sources, options.consistency);
    if (progress) progress("mvs: no sparse points; " + std::to_string(ties) + " tie points added");
  }
  summary.views = ws.views.size();
  summary.seconds = since(start);
  summary.seconds_per_view = match_seconds / double(ws.views.size());
  if (progress) {
    char line[160];
    std::snprintf(line, sizeof line, "mvs: geometric pass kept %zu depths over %zu views",
                  summary.depth_pixels, summary.views);
    progress(line);
  }
  return summary;
}

}  // namespace mvs
