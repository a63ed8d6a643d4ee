// The scan folder: what `scanhost scan` writes and `scanhost reconstruct` reads. A plain folder of
// images is read the same way, with the angles unknown unless an angle list is given.
//
//   <scan>/scan.json        {"format": 2, "images": N, "intrinsics": {optional}, ...}
//   <scan>/journal.jsonl    one object per accepted shot, in capture order:
//                           {"index": 0, "file": "images/0000.jpg", "commanded_deg": 0.0, ...}
//   <scan>/images/NNNN.jpg
//   <scan>/background.jpg   optional: the empty platter, same camera
//   <scan>/reconstruction/  written by `scanhost reconstruct`
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scanfolder {

// Pinhole intrinsics in pixels, COLMAP's conventions; k1 is used by SIMPLE_RADIAL only.
struct CameraIntrinsics {
  std::string model = "PINHOLE";  // "PINHOLE" or "SIMPLE_RADIAL"
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0, k1 = 0;
};

struct Shot {
  int index = 0;                        // capture order
  std::string name;                     // image path relative to ScanInput::image_dir
  std::optional<double> commanded_deg;  // turntable angle asked for
  std::optional<double> reported_deg;   // angle the board reported after the move
  bool upside_down = false;             // image rotated 180° in its plane (Middlebury's gantry)
};

struct ScanInput {
  std::filesystem::path root;       // the folder given by the user
  std::filesystem::path image_dir;  // Shot::name is relative to this
  bool is_scan_folder = false;      // false: a plain folder of images
  std::vector<Shot> shots;
  std::optional<CameraIntrinsics> camera;
  std::optional<std::filesystem::path> background;

  // True when every shot has a commanded angle.
  bool has_angles() const;
};

// File extensions taken as images in a plain folder (lower case, with the dot).
bool is_image_file(const std::filesystem::path& path);

// Reads a scan folder (scan.json + journal.jsonl). Throws std::runtime_error naming the file, the
// line and what is wrong.
ScanInput read_scan_folder(const std::filesystem::path& dir);

// Reads a plain folder of images, sorted by file name; angles unknown. Throws when it has none.
ScanInput read_image_folder(const std::filesystem::path& dir);

// A scan folder when `dir` holds scan.json, otherwise a plain folder of images.
ScanInput open_input(const std::filesystem::path& dir);

// The "camera" object of scan.json (also used by the turntable calibration file). from_json throws
// nlohmann::json::exception or std::runtime_error on a missing or bad field.
void to_json(nlohmann::json& j, const CameraIntrinsics& camera);
void from_json(const nlohmann::json& j, CameraIntrinsics& camera);

}  // namespace scanfolder
