#include "scanfolder/records.h"

#include <stdexcept>

#include "util/text_file.h"

namespace scanfolder {
namespace fs = std::filesystem;
using nlohmann::json;

double ScanManifest::commanded_deg(int index) const {
  return start_deg + direction * 360.0 * index / images;
}

json manifest_to_json(const ScanManifest& m) {
  return json{{"format", kScanFormat},
              {"images", m.images},
              {"start_deg", m.start_deg},
              {"direction", m.direction > 0 ? "ccw" : "cw"},
              {"step_deg", 360.0 / m.images},
              {"mode", m.mode},
              {"intrinsics", m.intrinsics},
              {"camera", m.camera},
              {"board", m.board},
              {"machine_profile", m.profile},
              {"created", m.created},
              {"homed", m.homed}};
}

ScanManifest manifest_from_json(const json& j) {
  if (!j.is_object()) throw std::runtime_error("not a JSON object");
  const int format = j.at("format").get<int>();
  if (format != 1 && format != kScanFormat) {
    throw std::runtime_error("unsupported format " + std::to_string(format) + " (expected 1 or " +
                             std::to_string(kScanFormat) + ")");
  }
  ScanManifest m;
  m.images = j.at("images").get<int>();
  if (m.images < 1) throw std::runtime_error("\"images\" must be at least 1");
  m.start_deg = j.value("start_deg", 0.0);
  const std::string direction = j.value("direction", std::string("ccw"));
  if (direction != "ccw" && direction != "cw") {
    throw std::runtime_error("\"direction\" must be \"ccw\" or \"cw\", not \"" + direction + "\"");
  }
  m.direction = direction == "cw" ? -1 : +1;
  m.mode = j.value("mode", std::string("step"));
  const bool legacy = format == 1;
  m.intrinsics = j.value(legacy ? "camera" : "intrinsics", json());
  m.camera = j.value(legacy ? "camera_device" : "camera", std::string());
  m.board = j.value("board", std::string());
  m.profile = j.value("machine_profile", json());
  m.created = j.value("created", std::string());
  m.homed = j.value("homed", false);
  return m;
}

ScanManifest read_manifest(const fs::path& dir) {
  const fs::path path = dir / "scan.json";
  if (!fs::is_regular_file(path)) {
    throw std::runtime_error(dir.string() + " is not a scan folder (no scan.json)");
  }
  try {
    return manifest_from_json(json::parse(util::read_text(path)));
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

json record_to_json(const ShotRecord& r) {
  return json{{"index", r.index},
              {"file", r.file},
              {"commanded_deg", r.commanded_deg},
              {"reported_deg", r.reported_deg ? json(*r.reported_deg) : json()},
              {"triggered_at", r.triggered_at},
              {"received_at", r.received_at},
              {"sharpness", r.sharpness},
              {"mean_level", r.mean_level},
              {"attempts", r.attempts},
              {"rejected", r.rejected},
              {"camera", r.camera},
              {"sha256", r.sha256},
              {"board_session", r.board_session}};
}

ShotRecord record_from_json(const json& j) {
  if (!j.is_object()) throw std::runtime_error("not a JSON object");
  ShotRecord r;
  r.index = j.at("index").get<int>();
  r.file = j.at("file").get<std::string>();
  const fs::path file(r.file);
  if (r.file.empty() || file.is_absolute() ||
      file.lexically_normal().string().rfind("..", 0) == 0) {
    throw std::runtime_error("\"file\" must be a path inside the scan folder: " + r.file);
  }
  r.commanded_deg = j.at("commanded_deg").get<double>();
  if (j.contains("reported_deg") && !j["reported_deg"].is_null()) {
    r.reported_deg = j["reported_deg"].get<double>();
  }
  r.triggered_at = j.value("triggered_at", std::string());
  r.received_at = j.value("received_at", std::string());
  r.sharpness = j.value("sharpness", 0.0);
  r.mean_level = j.value("mean_level", 0.0);
  r.attempts = j.value("attempts", 1);
  r.rejected = j.value("rejected", std::vector<std::string>());
  r.camera = j.value("camera", std::string());
  r.sha256 = j.value("sha256", std::string());
  r.board_session = j.value("board_session", 0);
  return r;
}

}  // namespace scanfolder
