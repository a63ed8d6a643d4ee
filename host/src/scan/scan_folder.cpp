#include "scan/scan_folder.h"

#include "util/text_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace scan {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using util::read_text;

std::optional<double> optional_number(const json& object, const char* key) {
  if (!object.contains(key) || object[key].is_null()) return std::nullopt;
  return object[key].get<double>();
}

Shot shot_from_journal_line(const json& line, const fs::path& root) {
  Shot shot;
  shot.index = line.at("index").get<int>();
  shot.name = line.at("file").get<std::string>();
  shot.commanded_deg = optional_number(line, "commanded_deg");
  shot.reported_deg = optional_number(line, "reported_deg");
  if (shot.name.empty() || fs::path(shot.name).is_absolute() ||
      fs::path(shot.name).lexically_normal().string().rfind("..", 0) == 0) {
    throw std::runtime_error("\"file\" must be a path inside the scan folder: " + shot.name);
  }
  if (!fs::is_regular_file(root / shot.name)) {
    throw std::runtime_error("image " + (root / shot.name).string() + " is missing");
  }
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
    throw std::runtime_error("camera model must be PINHOLE or SIMPLE_RADIAL, not " + camera.model);
  }
  camera.width = j.at("width").get<int>();
  camera.height = j.at("height").get<int>();
  camera.fx = j.at("fx").get<double>();
  camera.fy = j.value("fy", camera.fx);
  camera.cx = j.value("cx", camera.width / 2.0);
  camera.cy = j.value("cy", camera.height / 2.0);
  camera.k1 = j.value("k1", 0.0);
  if (camera.width <= 0 || camera.height <= 0 || camera.fx <= 0 || camera.fy <= 0) {
    throw std::runtime_error("camera width, height, fx and fy must be positive");
  }
}

ScanInput read_scan_folder(const fs::path& dir) {
  ScanInput input;
  input.root = dir;
  input.image_dir = dir;
  input.is_scan_folder = true;

  const fs::path scan_json = dir / "scan.json";
  json header;
  try {
    header = json::parse(read_text(scan_json));
    if (header.at("format").get<int>() != 1) {
      throw std::runtime_error("unsupported format " + header["format"].dump() + " (expected 1)");
    }
    if (header.contains("camera") && !header["camera"].is_null()) {
      input.camera = header["camera"].get<CameraIntrinsics>();
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(scan_json.string() + ": " + e.what());
  }

  const fs::path journal = dir / "journal.jsonl";
  std::istringstream lines(read_text(journal));
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      input.shots.push_back(shot_from_journal_line(json::parse(line), dir));
    } catch (const std::exception& e) {
      throw std::runtime_error(journal.string() + " line " + std::to_string(number) + ": " +
                               e.what());
    }
  }
  if (input.shots.empty()) throw std::runtime_error(journal.string() + ": no shots");
  const int declared = header.value("images", static_cast<int>(input.shots.size()));
  if (declared != static_cast<int>(input.shots.size())) {
    throw std::runtime_error(scan_json.string() + " declares " + std::to_string(declared) +
                             " images but the journal lists " + std::to_string(input.shots.size()));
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

}  // namespace scan
