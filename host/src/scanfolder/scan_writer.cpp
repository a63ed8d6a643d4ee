#include "scanfolder/scan_writer.h"

#include "scanfolder/image_file.h"
#include "util/json_input.h"
#include "util/printable.h"
#include "util/text_file.h"

#include <fcntl.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace scanfolder {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void system_error(const std::string& what, const fs::path& path) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

void write_all(int fd, const std::string& bytes, const fs::path& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) system_error("cannot write", path);
    done += static_cast<size_t>(n);
  }
}

void fsync_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) system_error("cannot open folder", dir);
  const int result = ::fsync(fd);
  ::close(fd);
  if (result != 0) system_error("cannot fsync folder", dir);
}

// Appends one line and fsyncs it before returning: the record is on disk before the next move.
void append_line(const fs::path& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) system_error("cannot open", path);
  try {
    write_all(fd, line + "\n", path);
    if (::fsync(fd) != 0) system_error("cannot fsync", path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

// Creates (or truncates) `path`, writes `bytes` and fsyncs it; on failure removes it.
void write_synced(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) system_error("cannot create", path);
  try {
    write_all(fd, bytes, path);
    if (::fsync(fd) != 0) system_error("cannot fsync", path);
  } catch (...) {
    ::close(fd);
    ::unlink(path.c_str());
    throw;
  }
  ::close(fd);
}

// A last journal record whose image has no name yet: a crash inside commit() after the record
// was fsynced but before the rename was. Completes the rename when the temporary file holds the
// recorded bytes; false when it does not (the shot is then taken again).
bool finish_commit(const fs::path& dir, const ShotRecord& record) {
  const fs::path temporary = dir / (record.file + ".tmp");
  if (!fs::is_regular_file(temporary)) return false;
  const std::string image = util::read_text(temporary, util::kMaxImageBytes);
  if (sha256_hex(image.data(), image.size()) != record.sha256) return false;
  if (::rename(temporary.c_str(), (dir / record.file).c_str()) != 0) {
    system_error("cannot rename onto", dir / record.file);
  }
  fsync_folder((dir / record.file).parent_path());
  return true;
}

using util::read_text;

}  // namespace

std::string sha256_hex(const void* data, size_t size) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data, size, digest, &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

std::string utc_timestamp(std::chrono::system_clock::time_point time) {
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(time.time_since_epoch()).count();
  const std::time_t seconds = static_cast<std::time_t>(ms / 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(ms % 1000));
  return buffer;
}

void write_file_atomically(const fs::path& path, const std::string& bytes) {
  const fs::path temporary = path.string() + ".tmp";
  write_synced(temporary, bytes);
  if (::rename(temporary.c_str(), path.c_str()) != 0) system_error("cannot rename onto", path);
  fsync_folder(path.parent_path().empty() ? fs::path(".") : path.parent_path());
}

std::string ScanFolder::file_for(int index, const std::string& extension) {
  char name[32];
  std::snprintf(name, sizeof name, "images/%04d", index);
  return name + extension;
}

ScanFolder ScanFolder::create(const fs::path& dir, const ScanManifest& manifest) {
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    throw std::runtime_error(dir.string() + " is a file, not a folder: give another --out");
  }
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    // Only a scan folder can be resumed; anything else is not ours to touch.
    const bool scan = fs::is_regular_file(dir / "scan.json");
    throw std::runtime_error(
        dir.string() + " already exists and is not empty: give another --out" +
        (scan ? ", or continue this scan with --resume " + dir.string() : std::string()));
  }
  if (manifest.images < 1) throw std::runtime_error("a scan needs at least one image");
  fs::create_directories(dir / "images");
  write_file_atomically(dir / "scan.json", manifest_to_json(manifest).dump(2) + "\n");
  write_file_atomically(dir / "journal.jsonl", "");
  ScanFolder folder;
  folder.dir_ = dir;
  folder.manifest_ = manifest;
  return folder;
}

ScanFolder ScanFolder::open_for_resume(const fs::path& dir) {
  ScanFolder folder;
  folder.dir_ = dir;
  folder.manifest_ = read_manifest(dir);
  fs::create_directories(dir / "images");
  const fs::path journal = dir / "journal.jsonl";
  const std::string text = fs::exists(journal) ? read_text(journal) : std::string();
  size_t kept = 0;  // bytes of whole, valid lines
  for (size_t start = 0; start < text.size();) {
    const size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end == std::string::npos ? end : end - start);
    const std::string where =
        journal.string() + " line " + std::to_string(folder.shots_.size() + 1);
    // Only the last line can be torn (a write cut short): it does not parse. A line that
    // parses but breaks a rule is no accident, wherever it is.
    nlohmann::json parsed;
    try {
      parsed = util::parse_json(line, util::kMaxTextBytes);
    } catch (const util::JsonInputError& e) {
      if (end == std::string::npos || text.find('\n', end + 1) == std::string::npos) break;  // torn
      throw std::runtime_error(where + ": " + e.what());
    }
    ShotRecord record;
    try {
      record = record_from_json(parsed);
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    if (end == std::string::npos) break;  // complete JSON but no line end: rewrite it
    if (record.index != folder.next_index()) {
      throw std::runtime_error(where + ": index " + std::to_string(record.index) + ", expected " +
                               std::to_string(folder.next_index()));
    }
    if (record.sha256.empty()) {
      throw std::runtime_error(where + ": no sha256: only a folder written by `scanhost scan` " +
                               "can be resumed");
    }
    // scanhost names shot N images/NNNN.ext: anything else (`..`, an absolute path, another
    // shot's file) is not a journal it wrote.
    const fs::path named(record.file);
    if (record.file != file_for(record.index, named.extension().string()) ||
        named.extension().string().size() > 8) {
      throw std::runtime_error(where + ": file \"" + util::printable(record.file, 80) +
                               "\" is not " + file_for(record.index, ".jpg") +
                               " (or another extension): not a journal scanhost wrote");
    }
    if (folder.next_index() >= folder.manifest_.images) {
      throw std::runtime_error(where + ": more records than the " +
                               std::to_string(folder.manifest_.images) +
                               " images scan.json declares");
    }
    const bool last = end + 1 == text.size();
    if (last && !fs::exists(fs::symlink_status(dir / record.file)) && !finish_commit(dir, record)) {
      break;
    }
    const std::string image = read_image(checked_image_path(dir, record.file));
    if (sha256_hex(image.data(), image.size()) != record.sha256) {
      throw std::runtime_error((dir / record.file).string() +
                               " does not match its checksum in the journal: it was changed");
    }
    folder.shots_.push_back(record);
    start = end + 1;
    kept = start;
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(dir / "images")) {
    if (entry.path().extension() == ".tmp") fs::remove(entry.path());  // a write cut short
  }
  if (kept != text.size()) write_file_atomically(journal, text.substr(0, kept));
  return folder;
}

StagedImage::StagedImage(StagedImage&& other) noexcept
    : index_(other.index_),
      file_(std::move(other.file_)),
      temporary_(std::move(other.temporary_)),
      written_(std::move(other.written_)),
      pending_(other.pending_) {
  other.pending_ = false;
}

StagedImage::~StagedImage() {
  if (!pending_) return;
  try {
    if (written_.valid()) written_.get();
  } catch (const std::exception&) {  // the write failed: the file is already gone
  }
  ::unlink(temporary_.c_str());
}

StagedImage ScanFolder::stage(const std::vector<uint8_t>& image,
                              const std::string& extension) const {
  StagedImage staged;
  staged.index_ = next_index();
  staged.file_ = file_for(staged.index_, extension);
  staged.temporary_ = dir_ / (staged.file_ + ".tmp");
  staged.written_ = std::async(std::launch::async, [bytes = std::string(image.begin(), image.end()),
                                                    path = staged.temporary_] {
    write_synced(path, bytes);
    return sha256_hex(bytes.data(), bytes.size());
  });
  return staged;
}

void ScanFolder::commit(ShotRecord record, StagedImage image) {
  if (record.index != next_index() || image.index_ != record.index) {
    throw std::logic_error("shot " + std::to_string(record.index) + " committed out of order");
  }
  record.sha256 = image.written_.get();
  record.file = image.file_;
  const fs::path path = dir_ / record.file;
  if (::rename(image.temporary_.c_str(), path.c_str()) != 0)
    system_error("cannot rename onto", path);
  image.pending_ = false;
  // Two independent fsyncs at once (the file system commits them together); resume copes with a
  // crash between them (finish_commit).
  std::future<void> folder_synced =
      std::async(std::launch::async, fsync_folder, path.parent_path());
  append_line(dir_ / "journal.jsonl", record_to_json(record).dump());
  folder_synced.get();
  shots_.push_back(std::move(record));
}

void ScanFolder::commit(ShotRecord record, const std::vector<uint8_t>& image,
                        const std::string& extension) {
  StagedImage staged = stage(image, extension);
  commit(std::move(record), std::move(staged));
}

}  // namespace scanfolder
