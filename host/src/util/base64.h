// Base64 (RFC 4648, with padding), for binary data inlined in a web page as a data: URI or in
// JSON. Written here: none of the project's libraries offers it as a public API (OpenCV's is
// internal), and it is twenty lines.
#pragma once

#include <cstddef>
#include <string>

namespace util {

std::string base64_encode(const void* data, size_t size);
inline std::string base64_encode(const std::string& bytes) {
  return base64_encode(bytes.data(), bytes.size());
}

}  // namespace util
