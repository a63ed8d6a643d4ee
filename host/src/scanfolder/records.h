// The scan folder's two records, as `scanhost scan` writes them and everything else reads them:
// scan.json (ScanManifest, written once) and journal.jsonl (one ShotRecord a line, in capture
// order). docs/scan-folder.md gives every key.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scanfolder {

// The format scan.json is written in. Format 1 named the intrinsics "camera" and the camera's
// description "camera_device"; it is still read.
constexpr int kScanFormat = 2;

struct ScanManifest {
  int images = 0;  // N, evenly spaced over 360°
  double start_deg = 0;
  int direction = +1;  // +1 counter-clockwise from above, -1 clockwise
  std::string mode = "step";
  std::string camera;         // the camera's description
  std::string board;          // firmware identity from the boot banner
  nlohmann::json profile;     // the machine profile in use
  nlohmann::json intrinsics;  // scanfolder::CameraIntrinsics as JSON when known, else null
  std::string created;        // UTC, ISO 8601
  // The angles are the home switch's (the first run homed): a resume on a board that restarted
  // homes again. Without it only a board that kept its session (it did not restart) resumes.
  bool homed = false;
  // The turntable angle of shot `index`: start + direction * index * 360 / N (not wrapped).
  double commanded_deg(int index) const;
};

struct ShotRecord {
  int index = 0;
  std::string file;  // relative to the scan folder, e.g. images/0007.jpg
  double commanded_deg = 0;
  std::optional<double> reported_deg;  // from the board's `@done` / `@pos`
  std::string triggered_at;            // UTC, ISO 8601 with milliseconds
  std::string received_at;
  double sharpness = 0;
  double mean_level = 0;
  int attempts = 1;                   // captures taken for this shot, the kept one included
  std::vector<std::string> rejected;  // why the earlier attempts were not kept
  std::string camera;
  std::string sha256;  // of the image file; empty when the folder was made by hand
  // The board's session id (SESSION) when the shot was taken; 0: unknown. A board that answers
  // the last shot's id has not restarted since, and its angles are still the scan's.
  int board_session = 0;
};

nlohmann::json manifest_to_json(const ScanManifest& manifest);
// Throws std::runtime_error (or nlohmann::json::exception) saying which key is missing or bad.
ScanManifest manifest_from_json(const nlohmann::json& j);
// <dir>/scan.json read and parsed; errors name the file.
ScanManifest read_manifest(const std::filesystem::path& dir);

// One journal line and back; record_from_json throws on a missing or bad field, and on a "file"
// that is not a relative path below the folder (absolute, or with "..").
nlohmann::json record_to_json(const ShotRecord& record);
ShotRecord record_from_json(const nlohmann::json& j);

// A journal record and the line of <scan>/journal.jsonl it was read from.
struct JournalEntry {
  int line = 0;
  ShotRecord record;
};

// <dir>/journal.jsonl read and parsed: blank lines skipped, each record's index the next in
// capture order and each image named once. Throws std::runtime_error naming the file, the line
// and what is wrong. The images are not opened.
std::vector<JournalEntry> read_journal(const std::filesystem::path& dir);

}  // namespace scanfolder
