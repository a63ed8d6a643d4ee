#include "scanfolder/scan_input.h"

#include "scanfolder/image_file.h"
#include "scanfolder/records.h"
#include "scanfolder/scan_writer.h"
#include "util/json_input.h"
#include "util/printable.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace scanfolder {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The image a journal record names, checked: inside the folder once links are resolved, a
// regular file, a whole JPEG, the bytes the journal's checksum was taken of.
Shot shot_from_record(const ShotRecord& record, const fs::path& root) {
  const fs::path real = checked_image_path(root, record.file);
  const std::string bytes = read_image(real);
  if (!record.sha256.empty() && sha256_hex(bytes.data(), bytes.size()) != record.sha256) {
    throw std::runtime_error("image " + util::printable((root / record.file).string()) +
                             " does not match its checksum in the journal: it was changed");
  }
  Shot shot;
  shot.index = record.index;
  shot.name = record.file;
  shot.commanded_deg = record.commanded_deg;
  shot.reported_deg = record.reported_deg;
  return shot;
}

}  // namespace

bool ScanInput::has_angles() const {
  return !shots.empty() && std::all_of(shots.begin(), shots.end(),
                                       [](const Shot& s) { return s.commanded_deg.has_value(); });
}

bool is_image_file(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".tif" || ext == ".tiff" ||
         ext == ".bmp" || ext == ".ppm" || ext == ".pgm";
}

void to_json(json& j, const CameraIntrinsics& camera) {
  j = json{{"model", camera.model}, {"width", camera.width}, {"height", camera.height},
           {"fx", camera.fx},       {"fy", camera.fy},       {"cx", camera.cx},
           {"cy", camera.cy}};
  if (camera.model == "SIMPLE_RADIAL") j["k1"] = camera.k1;
}

void from_json(const json& j, CameraIntrinsics& camera) {
  camera.model = j.value("model", std::string("PINHOLE"));
  if (camera.model != "PINHOLE" && camera.model != "SIMPLE_RADIAL") {
    throw std::runtime_error("camera model must be PINHOLE or SIMPLE_RADIAL, not " +
                             util::printable(camera.model, 40));
  }
  camera.width = static_cast<int>(util::json_integer(j, "width", 1, 1 << 16));
  camera.height = static_cast<int>(util::json_integer(j, "height", 1, 1 << 16));
  camera.fx = util::json_number(j, "fx");
  camera.fy = util::json_number(j, "fy", camera.fx);
  camera.cx = util::json_number(j, "cx", camera.width / 2.0);
  camera.cy = util::json_number(j, "cy", camera.height / 2.0);
  camera.k1 = util::json_number(j, "k1", 0.0);
  if (camera.width <= 0 || camera.height <= 0 || camera.fx <= 0 || camera.fy <= 0) {
    throw std::runtime_error("camera width, height, fx and fy must be positive");
  }
}

ScanInput read_scan_folder(const fs::path& dir) {
  ScanInput input;
  input.root = dir;
  input.image_dir = dir;
  input.is_scan_folder = true;

  const ScanManifest manifest = read_manifest(dir);
  if (!manifest.intrinsics.is_null()) {
    try {
      input.camera = manifest.intrinsics.get<CameraIntrinsics>();
    } catch (const std::exception& e) {
      throw std::runtime_error((dir / "scan.json").string() + ": intrinsics: " + e.what());
    }
  }

  const fs::path journal = dir / "journal.jsonl";
  for (const JournalEntry& entry : read_journal(dir)) {
    try {
      input.shots.push_back(shot_from_record(entry.record, dir));
    } catch (const std::exception& e) {
      throw std::runtime_error(journal.string() + " line " + std::to_string(entry.line) + ": " +
                               e.what());
    }
  }
  if (input.shots.empty()) throw std::runtime_error(journal.string() + ": no shots");
  const int declared = manifest.images;
  if (declared != static_cast<int>(input.shots.size())) {
    throw std::runtime_error((dir / "scan.json").string() + " declares " +
                             std::to_string(declared) + " images but the journal lists " +
                             std::to_string(input.shots.size()));
  }
  if (fs::is_regular_file(dir / "background.jpg")) input.background = dir / "background.jpg";
  return input;
}

ScanInput read_image_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a folder");
  ScanInput input;
  input.root = dir;
  input.image_dir = dir;
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && is_image_file(entry.path())) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) throw std::runtime_error(dir.string() + ": no images (jpg, png, tif)");
  for (size_t i = 0; i < names.size(); ++i) {
    read_image(checked_image_path(dir, names[i]));  // a link out, or a JPEG cut short
    Shot shot;
    shot.index = static_cast<int>(i);
    shot.name = names[i];
    input.shots.push_back(shot);
  }
  return input;
}

ScanInput open_input(const fs::path& dir) {
  if (fs::is_regular_file(dir / "scan.json")) return read_scan_folder(dir);
  return read_image_folder(dir);
}

}  // namespace scanfolder
