// Whole-file reads for what scanhost reads from outside: the small JSON and text files of a scan
// folder, its images, settings files. Each read is bounded, so that /dev/zero or a huge file
// named by a hostile folder ends in an error instead of the memory running out.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace util {

constexpr size_t kMaxTextBytes = 64u << 20;    // journals, scan.json, settings, metadata
constexpr size_t kMaxImageBytes = 512u << 20;  // one image file

// The bytes of a regular file of at most max_bytes; throws std::runtime_error naming it when it
// is missing, not a regular file, larger, or cannot be read.
std::string read_text(const std::filesystem::path& path, size_t max_bytes = kMaxTextBytes);

}  // namespace util
