#include "scanfolder/image_file.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "util/printable.h"
#include "util/text_file.h"

namespace scanfolder {
namespace fs = std::filesystem;

fs::path checked_image_path(const fs::path& root, const std::string& file) {
  const std::string shown = util::printable(file, 200);
  const fs::path relative(file);
  if (file.empty() || relative.is_absolute()) {
    throw std::runtime_error("image \"" + shown + "\" is not a path inside the scan folder");
  }
  if (std::any_of(file.begin(), file.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
    throw std::runtime_error("image \"" + shown + "\" has a control character in its name");
  }
  const fs::path path = root / relative;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) {
    throw std::runtime_error("image " + util::printable(path.string()) + " is missing");
  }
  const fs::path real = fs::weakly_canonical(path, error);
  const fs::path real_root = fs::canonical(root, error);
  const auto [end, unused] =
      std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end());
  if (error || end != real_root.end()) {
    throw std::runtime_error("image " + util::printable(path.string()) +
                             " leads outside the scan folder (to " +
                             util::printable(real.string()) + ")");
  }
  if (!fs::is_regular_file(real)) {
    throw std::runtime_error("image " + util::printable(path.string()) + " is not a regular file");
  }
  return real;
}

std::optional<std::string> image_problem(const std::string& bytes, const fs::path& name) {
  std::string ext = name.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".jpg" && ext != ".jpeg") return std::nullopt;
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(bytes[i]); };
  if (bytes.size() < 4 || byte(0) != 0xFF || byte(1) != 0xD8) {
    return "not a JPEG (no start-of-image marker)";
  }
  // Some cameras pad after the end-of-image marker; a cut-short file has no marker at all.
  const size_t tail = bytes.size() > 4096 ? bytes.size() - 4096 : 2;
  for (size_t i = bytes.size() - 1; i > tail; --i) {
    if (byte(i - 1) == 0xFF && byte(i) == 0xD9) return std::nullopt;
  }
  return "truncated JPEG (no end-of-image marker): the file was cut short";
}

std::string read_image(const fs::path& path) {
  std::string bytes = util::read_text(path, util::kMaxImageBytes);
  if (const std::optional<std::string> problem = image_problem(bytes, path)) {
    throw std::runtime_error("image " + util::printable(path.string()) + ": " + *problem);
  }
  return bytes;
}

}  // namespace scanfolder
