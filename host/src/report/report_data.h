// What a report is made of, read from disk: the scan folder's records (scan.json, journal.jsonl)
// or a plain folder's images, and what the reconstruction left in its workspace (metrics.json,
// the sparse model, cloud.ply, mesh.glb, the masks). A piece that is missing is absent here; one
// that cannot be read is absent and its reason kept in `problems`, so that the report of a failed
// or partial reconstruction still says what happened.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cloud/point_cloud.h"
#include "scanfolder/records.h"

namespace report {

// The platter's frame of metrics.json's dense.frame: millimetres, z up along the axis.
struct Frame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // rows: the frame's axes
  double unit_mm = 1;                                      // model units per millimetre
  Eigen::Vector3d to_frame(const Eigen::Vector3d& p) const {
    return rotation * (p - origin) / unit_mm;
  }
};

// A registered view of the sparse model, in the report's frame (the platter's when known).
struct ViewPose {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d camera_to_world = Eigen::Matrix3d::Identity();  // columns: x, y, z (forward)
  double half_width = 0.5, half_height = 0.5;  // tangents of the half field of view
};

struct Shot {
  std::string name;  // as metrics.json and the model name it: relative to the image folder
  std::filesystem::path image;
  std::optional<std::filesystem::path> mask;     // <workspace>/masks/<name>.png when made
  std::optional<scanfolder::ShotRecord> record;  // a scan folder's journal line
  std::optional<double> commanded_deg, measured_deg, angle_error_deg;
  bool registered = false;
};

struct ReportData {
  std::filesystem::path input;      // the scan folder or plain folder of images
  std::filesystem::path workspace;  // where the reconstruction wrote
  bool is_scan_folder = false;
  std::optional<scanfolder::ScanManifest> manifest;
  nlohmann::json metrics;  // metrics.json; null when missing
  std::vector<Shot> shots;
  std::optional<Frame> frame;
  std::string units = "model units";        // "mm" with a frame
  std::vector<ViewPose> views;              // the sparse model's registered images
  std::vector<double> reprojection_errors;  // pixels, one per observation of a 3D point
  std::vector<int> track_lengths;           // one per 3D point
  std::optional<cloud::PointCloud> cloud;   // cloud.ply in the report's frame
  cloud::PointCloud sparse_points;          // the sparse model's, in the report's frame
  std::optional<std::string> glb;           // mesh.glb's bytes (already in the platter frame)
  // mesh.glb read (mesh.ply when the GLB is textured: it has the vertex colours), in the
  // report's frame and units: what spin.webp draws.
  std::optional<cloud::TriangleMesh> mesh;
  std::vector<std::string> problems;  // pieces that could not be read, and why
};

// Reads everything there is. Throws std::runtime_error only when `workspace` is not a folder or
// `input` is neither a scan folder nor a folder of images.
ReportData read_report_data(const std::filesystem::path& input,
                            const std::filesystem::path& workspace);

}  // namespace report
