#include "util/text_file.h"

#include <fstream>
#include <stdexcept>

namespace util {

std::string read_text(const std::filesystem::path& path, size_t max_bytes) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    throw std::runtime_error(path.string() + ": cannot be read (missing)");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw std::runtime_error(path.string() + ": not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  // Read up to one byte more than allowed: the size on disk may change while reading.
  std::string bytes;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    bytes.append(chunk, static_cast<size_t>(in.gcount()));
    if (bytes.size() > max_bytes) {
      throw std::runtime_error(path.string() + ": larger than " + std::to_string(max_bytes) +
                               " bytes, more than a scan ever writes there");
    }
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return bytes;
}

}  // namespace util
