// A simulated scan's groundtruth/ folder: what the virtual camera knew of each capture and of the
// object, written by `scanhost scan --sim` and read by the evaluation.
//
//   groundtruth/object.ply           the objects' mesh in the platter frame, mm
//   groundtruth/cameras/<stem>.json  one record per kept shot: intrinsics, poses, R and t
//                                    (x_camera = R x_platter + t), the platter's true angle
//   groundtruth/masks/<stem>.png     the object's true silhouette
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace scanfolder {

constexpr int kGroundTruthFormat = 1;

std::filesystem::path ground_truth_dir(const std::filesystem::path& scan_root);
std::filesystem::path object_mesh_path(const std::filesystem::path& scan_root);

// Writes cameras/<stem>.json and masks/<stem>.png under `groundtruth_dir`. Throws
// std::runtime_error naming the file that cannot be written.
void write_capture_truth(const std::filesystem::path& groundtruth_dir, const std::string& stem,
                         const nlohmann::json& record, const std::vector<uint8_t>& mask_png);

// One capture's record; throws std::runtime_error naming the file when it is not one.
nlohmann::json read_capture_truth(const std::filesystem::path& path);

// The true platter-to-camera pose of every capture, by image file stem ("0003"); empty when the
// folder has no groundtruth/cameras/. Throws std::runtime_error naming a record without R and t.
std::map<std::string, geometry::Pose> read_true_poses(const std::filesystem::path& scan_root);

}  // namespace scanfolder
