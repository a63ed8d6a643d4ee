#include "util/disk_space.h"

#include <sys/statvfs.h>

namespace util {

std::optional<uint64_t> free_bytes(const std::filesystem::path& path) {
  std::filesystem::path existing = path;
  std::error_code error;
  while (!existing.empty() && !std::filesystem::exists(existing, error)) {
    existing = existing.parent_path();
  }
  struct statvfs fs {};
  if (statvfs(existing.empty() ? "." : existing.c_str(), &fs) != 0) return std::nullopt;
  return static_cast<uint64_t>(fs.f_bavail) * fs.f_frsize;
}

std::optional<std::string> disk_full_note(const std::filesystem::path& path) {
  const std::optional<uint64_t> free = free_bytes(path);
  if (!free || *free >= kLowDiskBytes) return std::nullopt;
  return "the disk holding " + path.string() + " is full (" + std::to_string(*free >> 20) +
         " MB free): free some space there, or give --out on another disk, and run again";
}

}  // namespace util
