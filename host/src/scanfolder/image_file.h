// The image files a scan folder names, read as untrusted input: a journal may name `..`, an
// absolute path, a link out of the folder, /dev/zero or a truncated JPEG.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace scanfolder {

// root/file, checked: `file` relative, its real path (links resolved) inside the real root, a
// regular file. Throws std::runtime_error saying which rule it breaks.
std::filesystem::path checked_image_path(const std::filesystem::path& root,
                                         const std::string& file);

// What is wrong with a JPEG's bytes (no start marker, cut short before its end marker), or
// nullopt; other formats are not looked into.
std::optional<std::string> image_problem(const std::string& bytes,
                                         const std::filesystem::path& name);

// The file's bytes (bounded), refused with the image's problem when it has one.
std::string read_image(const std::filesystem::path& path);

}  // namespace scanfolder
