// Whole-file reads for the small JSON and text files of a scan folder.
#pragma once

#include <filesystem>
#include <string>

namespace util {

// The file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string read_text(const std::filesystem::path& path);

}  // namespace util
