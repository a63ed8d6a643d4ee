// Whether the disk under a folder ran full: tools that fail on a full disk rarely say so.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace util {

constexpr uint64_t kLowDiskBytes = 64u << 20;  // less than this free counts as full

// Bytes free to this user on the file system holding `path` (or its nearest existing parent).
std::optional<uint64_t> free_bytes(const std::filesystem::path& path);

// "the disk holding PATH is full (N MB free): ..." when fewer than kLowDiskBytes are free.
std::optional<std::string> disk_full_note(const std::filesystem::path& path);

}  // namespace util
