#include "scanfolder/records.h"

#include <set>
#include <sstream>
#include <stdexcept>

#include "util/json_input.h"
#include "util/printable.h"
#include "util/text_file.h"

namespace scanfolder {
namespace fs = std::filesystem;
using nlohmann::json;

constexpr int64_t kMaxImages = 100000;  // far beyond any scan (scan --images stops at 3600)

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
  const int format = static_cast<int>(util::json_integer(j, "format", 0, 1000));
  if (format != 1 && format != kScanFormat) {
    throw std::runtime_error("unsupported format " + std::to_string(format) + " (expected 1 or " +
                             std::to_string(kScanFormat) + ")");
  }
  ScanManifest m;
  m.images = static_cast<int>(util::json_integer(j, "images", 1, kMaxImages));
  m.start_deg = util::json_number(j, "start_deg", 0.0);
  const std::string direction = j.value("direction", std::string("ccw"));
  if (direction != "ccw" && direction != "cw") {
    throw std::runtime_error("\"direction\" must be \"ccw\" or \"cw\", not \"" +
                             util::printable(direction, 40) + "\"");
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
    return manifest_from_json(util::parse_json(util::read_text(path), util::kMaxTextBytes));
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
  r.index = static_cast<int>(util::json_integer(j, "index", 0, kMaxImages - 1));
  r.file = j.at("file").get<std::string>();
  const fs::path file(r.file);
  if (r.file.empty() || file.is_absolute() ||
      file.lexically_normal().string().rfind("..", 0) == 0) {
    throw std::runtime_error("\"file\" must be a path inside the scan folder: " +
                             util::printable(r.file, 200));
  }
  r.commanded_deg = util::json_number(j, "commanded_deg");
  if (j.contains("reported_deg") && !j["reported_deg"].is_null()) {
    r.reported_deg = util::json_number(j, "reported_deg");
  }
  r.triggered_at = j.value("triggered_at", std::string());
  r.received_at = j.value("received_at", std::string());
  r.sharpness = util::json_number(j, "sharpness", 0.0);
  r.mean_level = util::json_number(j, "mean_level", 0.0);
  r.attempts = static_cast<int>(util::json_integer(j, "attempts", 1, 1000, 1));
  r.rejected = j.value("rejected", std::vector<std::string>());
  r.camera = j.value("camera", std::string());
  r.sha256 = j.value("sha256", std::string());
  r.board_session = static_cast<int>(util::json_integer(j, "board_session", 0, 65535, 0));
  return r;
}

std::vector<JournalEntry> read_journal(const fs::path& dir) {
  const fs::path journal = dir / "journal.jsonl";
  std::istringstream lines(util::read_text(journal));
  std::vector<JournalEntry> entries;
  std::set<std::string> files;
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      ShotRecord record = record_from_json(util::parse_json(line, util::kMaxTextBytes));
      if (record.index != static_cast<int>(entries.size())) {
        throw std::runtime_error("index " + std::to_string(record.index) + ", expected " +
                                 std::to_string(entries.size()));
      }
      if (!files.insert(fs::path(record.file).lexically_normal().string()).second) {
        throw std::runtime_error("image " + util::printable(record.file) +
                                 " is named by an earlier record too");
      }
      entries.push_back({number, std::move(record)});
    } catch (const std::exception& e) {
      throw std::runtime_error(journal.string() + " line " + std::to_string(number) + ": " +
                               e.what());
    }
  }
  return entries;
}

}  // namespace scanfolder
