#include "mesh_truth.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "colmap/model.h"
#include "evaluation/ground_truth_accuracy.h"
#include "mesh/mesh_export.h"
#include "mesh/visual_hull.h"
#include "pipeline/reconstruction.h"
#include "scanfolder/ground_truth_files.h"

namespace dense_test {
namespace fs = std::filesystem;

namespace {

// The camera of one true record (x_camera = R x_platter + t), its silhouette of `object` drawn.
mesh::HullView true_view(const nlohmann::json& record, const cloud::TriangleMesh& object) {
  const nlohmann::json& c = record["camera"];
  Eigen::Matrix3d k;
  k << c["fx"].get<double>(), 0, c["cx"].get<double>(), 0, c["fy"].get<double>(),
      c["cy"].get<double>(), 0, 0, 1;
  Eigen::Matrix<double, 3, 4> pose;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose(i, j) = record["R"][i][j].get<double>();
    pose(i, 3) = record["t"][i].get<double>();
  }
  mesh::HullView view{k * pose,
                      cv::Mat::zeros(c["height"].get<int>(), c["width"].get<int>(), CV_8U)};
  std::vector<cv::Point> pixels(object.vertices.size());
  std::vector<bool> in_front(object.vertices.size());
  for (size_t i = 0; i < object.vertices.size(); ++i) {
    const Eigen::Vector3d h = view.projection * object.vertices[i].cast<double>().homogeneous();
    in_front[i] = h.z() > 0;
    pixels[i] = {int(std::lround(h.x() / h.z())), int(std::lround(h.y() / h.z()))};
  }
  for (const Eigen::Vector3i& f : object.triangles) {
    if (!in_front[size_t(f[0])] || !in_front[size_t(f[1])] || !in_front[size_t(f[2])]) continue;
    const cv::Point corners[3] = {pixels[size_t(f[0])], pixels[size_t(f[1])], pixels[size_t(f[2])]};
    cv::fillConvexPoly(view.mask, corners, 3, 255);
  }
  return view;
}

}  // namespace

int reconstruct_calibrated(const fs::path& scan, std::ostream& out, std::ostream& err) {
  pipeline::CalibrateCommand calibrate;
  calibrate.input = scan;
  calibrate.ground_truth = scan / "truth_par.txt";
  calibrate.calibration = scan / "turntable.calibration.json";
  if (const int status = pipeline::run_calibrate(calibrate, out, err)) return status;
  pipeline::ReconstructCommand reconstruct;
  reconstruct.input = scan;
  reconstruct.calibration = calibrate.calibration;
  return pipeline::run_reconstruct(reconstruct, out, err);
}

cloud::TriangleMesh mesh_in_truth_frame(const fs::path& scan) {
  const fs::path workspace = scan / "reconstruction";
  const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(workspace / "metrics.json"));
  const auto truth = evaluation::read_scan_ground_truth(scan);
  if (!truth || !metrics.contains("mesh") || !metrics["dense"].contains("frame")) {
    throw std::runtime_error(scan.string() + ": no mesh, no platter frame or no ground truth");
  }
  const nlohmann::json& frame = metrics["dense"]["frame"];
  Eigen::Matrix3f rotation;
  Eigen::Vector3f origin;
  for (int i = 0; i < 3; ++i) {
    origin[i] = frame["origin"][i].get<float>();
    for (int j = 0; j < 3; ++j) rotation(i, j) = frame["rotation"][i][j].get<float>();
  }
  const float unit = frame["unit_mm"].get<float>();
  const evaluation::GroundTruthFit fit =
      evaluation::fit_to_ground_truth(colmap::read_binary_model(workspace / "sparse"), *truth);
  cloud::TriangleMesh mesh = mesh::read_mesh(metrics["mesh"]["files"]["stl"].get<std::string>());
  for (Eigen::Vector3f& v : mesh.vertices) {
    const Eigen::Vector3f model = rotation.transpose() * v * unit + origin;
    v = fit.alignment.apply(model.cast<double>()).cast<float>();
  }
  return mesh;
}

std::vector<bool> outside_true_hull(const std::vector<Eigen::Vector3f>& points,
                                    const fs::path& scan, int margin_px, int min_views) {
  const auto truth = evaluation::read_scan_ground_truth(scan);
  const fs::path cameras = scanfolder::ground_truth_dir(scan) / "cameras";
  if (!truth || !fs::is_directory(cameras)) {
    throw std::runtime_error(scan.string() + " has no true cameras");
  }
  std::vector<mesh::HullView> views;
  for (const fs::directory_entry& entry : fs::directory_iterator(cameras)) {
    views.push_back(true_view(scanfolder::read_capture_truth(entry.path()), truth->mesh));
  }
  mesh::HullOptions options;
  const cv::Mat& any = views.front().mask;
  options.margin_fraction = margin_px / std::hypot(double(any.cols), double(any.rows));
  options.min_views = min_views;
  return mesh::outside_visual_hull(points, views, options);
}

}  // namespace dense_test
