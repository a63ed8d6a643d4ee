// What the virtual camera truly saw: per capture, where the platter was and the camera's pose and
// intrinsics (the record scanfolder/ground_truth_files.h stores); once, the objects' mesh in the
// platter frame (PLY). docs/simulator.md gives the formats.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

#include "scanfolder/ground_truth_files.h"
#include "sim/render.h"
#include "sim/render_exposure.h"
#include "sim/scene.h"

namespace sim {

// {"model": "PINHOLE", "width", "height", "fx", "fy", "cx", "cy"} (COLMAP's conventions).
nlohmann::json intrinsics_json(const PinholeCamera& camera);

// A rigid transform as a 4 × 4 row-major array of rows, and back (throws
// std::invalid_argument when the JSON is not a 4 × 4 array of numbers).
nlohmann::json isometry_json(const Eigen::Isometry3d& t);
Eigen::Isometry3d isometry_from_json(const nlohmann::json& j);

// The ground-truth record of one capture.
nlohmann::json ground_truth_json(const PinholeCamera& camera, const Exposure& exposure);

// Writes JSON (pretty) to a file; throws std::runtime_error naming it on failure.
void write_json_file(const nlohmann::json& j, const std::filesystem::path& path);

// Writes the scene's objects, merged, in the platter frame as a binary PLY.
void write_object_mesh(const Scene& scene, const std::filesystem::path& path);

// An 8-bit mask as PNG bytes in base64 (how a capture reply carries it), and back; decoding
// throws std::invalid_argument when the text is not base64 of a PNG.
std::string encode_mask_base64(const cv::Mat& mask);
cv::Mat decode_mask_base64(const std::string& text);

// Writes one capture's ground truth from the metadata of its frame (camera::Frame::metadata
// of a virtual camera capture) into a scan's groundtruth/ folder: cameras/<stem>.json and
// masks/<stem>.png. Throws std::runtime_error when the metadata holds no ground truth (not a
// virtual camera) or a file cannot be written.
void store_ground_truth(const std::filesystem::path& groundtruth_dir, const std::string& stem,
                        const std::map<std::string, std::string>& metadata);

}  // namespace sim
