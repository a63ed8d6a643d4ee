#include "scanfolder/ground_truth_files.h"

#include <stdexcept>

#include "scanfolder/scan_writer.h"
#include "util/json_input.h"
#include "util/text_file.h"

namespace scanfolder {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path ground_truth_dir(const fs::path& scan_root) {
  return scan_root / "groundtruth";
}

fs::path object_mesh_path(const fs::path& scan_root) {
  return ground_truth_dir(scan_root) / "object.ply";
}

void write_capture_truth(const fs::path& dir, const std::string& stem, const json& record,
                         const std::vector<uint8_t>& mask_png) {
  fs::create_directories(dir / "cameras");
  fs::create_directories(dir / "masks");
  write_file_atomically(dir / "cameras" / (stem + ".json"), record.dump(2) + "\n");
  write_file_atomically(dir / "masks" / (stem + ".png"),
                        std::string(mask_png.begin(), mask_png.end()));
}

json read_capture_truth(const fs::path& path) {
  json j;
  try {
    j = util::parse_json(util::read_text(path), util::kMaxTextBytes);
  } catch (const util::JsonInputError&) {
    // answered below as not a record
  }
  if (!j.is_object() || j.value("format", 0) != kGroundTruthFormat) {
    throw std::runtime_error(path.string() + ": not a ground-truth record (format " +
                             std::to_string(kGroundTruthFormat) + ")");
  }
  return j;
}

std::map<std::string, geometry::Pose> read_true_poses(const fs::path& scan_root) {
  std::map<std::string, geometry::Pose> poses;
  const fs::path cameras = ground_truth_dir(scan_root) / "cameras";
  if (!fs::is_directory(cameras)) return poses;
  for (const fs::directory_entry& entry : fs::directory_iterator(cameras)) {
    if (entry.path().extension() != ".json") continue;
    const json j = read_capture_truth(entry.path());
    try {
      geometry::Pose pose;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.rotation(r, c) = j.at("R").at(r).at(c).get<double>();
        pose.translation[r] = j.at("t").at(r).get<double>();
      }
      poses[entry.path().stem().string()] = pose;
    } catch (const json::exception&) {
      throw std::runtime_error(entry.path().string() + ": needs R (3 x 3) and t (3 numbers)");
    }
  }
  return poses;
}

}  // namespace scanfolder
