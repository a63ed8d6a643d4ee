// bench-dense: the CPU MVS per view at 1280x960 (`bench_dense mvs-small`: 320x240), coarse to
// fine against one level, wall and CPU time; and DBSCAN and SOR on a 1,000,000-point cloud
// against PCL's EuclideanClusterExtraction and StatisticalOutlierRemoval, in the same run.
// Prints name=value lines. The whole dense stage of an 80-view scan is bench_dense_stage.cpp.
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>

#include "cloud/dbscan.h"
#include "cloud/outliers.h"
#include "mvs/dense_stereo.h"
#include "synthetic_scene.h"

namespace {

template <class F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Process CPU seconds over all threads: on this shared, loaded machine wall time says more about
// the other jobs than about the code.
double cpu_seconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

struct MvsRun {
  double wall = 0, cpu = 0, accurate = 0;
};

// PatchMatch of views[0] against the others, timed, and its share of object pixels within 0.5 %.
MvsRun time_patch_match(const std::vector<mvs::View>& views, const mvs::DepthNormalMap& truth,
                        const mvs::PatchMatchOptions& options) {
  std::vector<const mvs::View*> sources;
  for (size_t i = 1; i < views.size(); ++i) sources.push_back(&views[i]);
  mvs::DepthNormalMap result;
  MvsRun run;
  const double cpu = cpu_seconds();
  run.wall = seconds([&] { result = mvs::patch_match(views[0], sources, {1.0f, 2.0f}, options); });
  run.cpu = cpu_seconds() - cpu;
  int object = 0, good = 0;
  for (int y = 0; y < truth.depth.rows; ++y) {
    for (int x = 0; x < truth.depth.cols; ++x) {
      const float d = truth.depth.at<float>(y, x), got = result.depth.at<float>(y, x);
      object += d > 0;
      good += d > 0 && got > 0 && std::abs(got - d) < 0.005f * d;
    }
  }
  run.accurate = double(good) / double(std::max(object, 1));
  return run;
}

// The PatchMatch on a synthetic 5-view ring at width x height: the default coarse-to-fine run
// against one level with the previous schedule (5 sweeps at full size), in the same run.
void bench_mvs(int width, int height) {
  const dense_test::Sphere sphere;
  std::vector<mvs::View> views;
  for (float a : {0.0f, -12.0f, 12.0f, -24.0f, 24.0f}) {
    views.push_back(dense_test::ring_view(a, 1.5f, width, height, sphere));
  }
  const mvs::DepthNormalMap truth = dense_test::true_maps(views[0], sphere);
  double load[3] = {0, 0, 0};
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  std::printf("mvs_image=%dx%d\nmvs_sources=%zu\nload_average=%.2f %.2f %.2f\n", width, height,
              views.size() - 1, load[0], load[1], load[2]);
  std::printf("mvs_object_share=%.3f\n",
              double(cv::countNonZero(truth.depth)) / double(truth.depth.total()));
  const MvsRun run = time_patch_match(views, truth, mvs::PatchMatchOptions{});
  mvs::PatchMatchOptions single;
  single.coarsest_size = 0;
  single.iterations = 5;
  const MvsRun base = time_patch_match(views, truth, single);
  std::printf("mvs_seconds_per_view=%.2f\nmvs_cpu_seconds_per_view=%.2f\n", run.wall, run.cpu);
  // What 2 idle cores would take: this machine is shared, and its load inflates wall time.
  std::printf("mvs_idle_2_core_seconds_per_view=%.2f\nmvs_target_seconds_per_view=5\n",
              run.cpu / 2);
  std::printf("mvs_depth_within_0.5pct=%.3f\n", run.accurate);
  std::printf("mvs_single_level_seconds_per_view=%.2f\nmvs_single_level_cpu_seconds=%.2f\n",
              base.wall, base.cpu);
  std::printf("mvs_single_level_depth_within_0.5pct=%.3f\n", base.accurate);
  std::printf("mvs_cpu_speedup_vs_single_level=%.2f\n", base.cpu / run.cpu);
  // COLMAP's own PatchMatch runs only on CUDA.
  std::printf("mvs_colmap=%s\n", mvs::colmap_has_cuda("colmap")
                                     ? "colmap patch_match_stereo present (not timed here)"
                                     : "none (this COLMAP has no CUDA: no patch_match_stereo)");
}

std::vector<Eigen::Vector3f> million_points() {
  // Eight Gaussian blobs and 5 % uniform noise in a 3 m box: about 20 neighbours within 2 cm.
  std::mt19937 rng(42);
  std::normal_distribution<float> gauss(0, 0.12f);
  std::uniform_real_distribution<float> unit(-1.5f, 1.5f);
  std::vector<Eigen::Vector3f> points;
  for (int b = 0; b < 8; ++b) {
    const Eigen::Vector3f c(unit(rng) * 0.7f, unit(rng) * 0.7f, unit(rng) * 0.7f);
    for (int i = 0; i < 118750; ++i)
      points.push_back(c + Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)));
  }
  while (points.size() < 1000000) points.emplace_back(unit(rng), unit(rng), unit(rng));
  return points;
}

void bench_cloud() {
  const auto points = million_points();
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl_cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) pcl_cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  const float eps = 0.02f;
  std::printf("cloud_points=%zu\neps=%.3f\nmin_pts=10\n", points.size(), eps);

  cloud::DbscanResult ours, ours_single;
  const double t_ours = seconds([&] { ours = cloud::dbscan(points, {eps, 10, 2'000'000}); });
  const double t_single = seconds([&] {
    ours_single = cloud::dbscan(points, {eps, 1, 2'000'000});
  });
  std::vector<pcl::PointIndices> pcl_clusters;
  const double t_pcl = seconds([&] {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(pcl_cloud);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
    ece.setClusterTolerance(eps);
    ece.setMinClusterSize(1);
    ece.setSearchMethod(tree);
    ece.setInputCloud(pcl_cloud);
    ece.extract(pcl_clusters);
  });
  // Same clusters: PCL's Euclidean clustering is DBSCAN with MinPts 1 (PCL's radius is <=, ours
  // <; ties have probability 0 in float data). Compare the partition of the largest clusters.
  size_t same = 0, largest = 0;
  for (const auto& c : pcl_clusters) largest = std::max(largest, c.indices.size());
  for (const auto& c : pcl_clusters) {
    if (c.indices.size() != largest) continue;
    const int32_t label = ours_single.labels[c.indices[0]];
    for (int i : c.indices) same += ours_single.labels[i] == label;
  }
  std::printf("dbscan_seconds=%.2f\ndbscan_clusters=%zu\n", t_ours, ours.clusters);
  std::printf("dbscan_minpts1_seconds=%.2f\ndbscan_minpts1_clusters=%zu\n", t_single,
              ours_single.clusters);
  std::printf("pcl_euclidean_clusters_seconds=%.2f\npcl_euclidean_clusters=%zu\n", t_pcl,
              pcl_clusters.size());
  std::printf("same_clusters=%s\n",
              pcl_clusters.size() == ours_single.clusters && same == largest ? "yes" : "no");
  std::printf("dbscan_speedup_vs_pcl=%.2f\ndbscan_target_speedup=3\n", t_pcl / t_ours);
  std::printf("open3d=skipped (python3-open3d is not packaged in Debian 12)\n");

  std::vector<uint8_t> keep;
  const double t_sor = seconds([&] { keep = cloud::statistical_outliers(points, 20, 2.0); });
  pcl::IndicesPtr kept(new pcl::Indices);
  const double t_pcl_sor = seconds([&] {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(pcl_cloud);
    sor.setMeanK(20);
    sor.setStddevMulThresh(2.0);
    sor.filter(*kept);
  });
  std::vector<uint8_t> pcl_keep(points.size(), 0);
  for (int i : *kept) pcl_keep[i] = 1;
  size_t differ = 0, ours_kept = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    differ += keep[i] != pcl_keep[i];
    ours_kept += keep[i];
  }
  std::printf("sor_k=20\nsor_std_ratio=2\nsor_seconds=%.2f\npcl_sor_seconds=%.2f\n", t_sor,
              t_pcl_sor);
  std::printf("sor_kept=%zu\npcl_sor_kept=%zu\nsor_kept_differ=%zu\n", ours_kept, kept->size(),
              differ);
  std::printf("sor_speedup_vs_pcl=%.2f\nsor_target_speedup=3\n", t_pcl_sor / t_sor);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  if (only.empty() || only == "mvs") bench_mvs(1280, 960);
  if (only == "mvs-small") bench_mvs(320, 240);
  if (only.empty() || only == "cloud") bench_cloud();
  return 0;
}
