// The writing side of the scan folder (scanfolder/scan_input.h reads it): scan.json written once,
// each image written atomically (temporary file, fsync, rename, folder fsync) and its journal
// record appended and fsynced before commit() returns, so that after a crash or Ctrl-C the folder
// holds only whole shots and `--resume` continues at the first missing one.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "scanfolder/records.h"

namespace scanfolder {

// A shot's image on its way to disk: ScanFolder::stage() writes its temporary file, fsyncs it and
// takes its SHA-256 on a worker thread while the shot is checked; commit() makes it the shot's
// file. Dropped uncommitted (a rejected shot, Ctrl-C), it waits for the worker and removes the
// file.
class StagedImage {
 public:
  StagedImage(StagedImage&& other) noexcept;
  StagedImage& operator=(StagedImage&&) = delete;
  ~StagedImage();

 private:
  friend class ScanFolder;
  StagedImage() = default;
  int index_ = 0;
  std::string file_;                  // relative to the scan folder
  std::filesystem::path temporary_;   // beside the final file
  std::future<std::string> written_;  // the SHA-256 once the bytes are on disk
  bool pending_ = true;               // the temporary file still belongs to this object
};

class ScanFolder {
 public:
  // Creates `dir` (which must not exist or be empty) with images/ and scan.json. Throws
  // std::runtime_error naming the folder.
  static ScanFolder create(const std::filesystem::path& dir, const ScanManifest& manifest);
  // Opens a folder written by create(): reads scan.json and the journal, drops a torn last
  // journal line and stray temporary files, checks every kept image against its checksum. A last
  // record whose image never got its name (a crash inside commit()) is completed from its
  // fsynced temporary file when that matches the checksum, else dropped.
  static ScanFolder open_for_resume(const std::filesystem::path& dir);

  const std::filesystem::path& dir() const { return dir_; }
  const ScanManifest& manifest() const { return manifest_; }
  const std::vector<ShotRecord>& shots() const { return shots_; }
  // The first shot not yet in the journal.
  int next_index() const { return static_cast<int>(shots_.size()); }
  bool complete() const { return next_index() >= manifest_.images; }
  // The file name (relative) that shot `index` gets.
  static std::string file_for(int index, const std::string& extension);
  // Starts writing the image of shot next_index() to its temporary file (see StagedImage).
  StagedImage stage(const std::vector<uint8_t>& image, const std::string& extension) const;
  // Waits for the staged file, renames it into place, then fsyncs the folder and appends and
  // fsyncs the record, both at once; `record.index` must be next_index(). Fills in record.file
  // and record.sha256. Throws std::runtime_error naming the file and the system's reason.
  void commit(ShotRecord record, StagedImage image);
  // stage() and commit() in one.
  void commit(ShotRecord record, const std::vector<uint8_t>& image, const std::string& extension);

 private:
  std::filesystem::path dir_;
  ScanManifest manifest_;
  std::vector<ShotRecord> shots_;
};

// Writes `bytes` to a temporary file beside `path`, fsyncs it, renames it over `path` and
// fsyncs the folder. Throws std::runtime_error naming the file and the system's reason.
void write_file_atomically(const std::filesystem::path& path, const std::string& bytes);
// Hex SHA-256 (OpenSSL).
std::string sha256_hex(const void* data, size_t size);
// UTC time as 2026-12-13T14:15:06.123Z.
std::string utc_timestamp(std::chrono::system_clock::time_point time);

}  // namespace scanfolder
