// The reply header of the network camera protocol (protocol/CAMERA.md, "What the host checks")
// read from the untrusted line a camera sent: apart from the socket, so that it can be tested
// and fuzzed on its own.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace camera {

// A successful `capture` reply's promise about the bytes that follow it.
struct CaptureHeader {
  uint64_t size = 0;
  uint32_t crc32 = 0;
  int width = 0, height = 0;
  std::map<std::string, std::string> metadata;  // strings as they are, other values as JSON text
};

// One reply header line: a JSON object within the protocol's bounds, version 1, "ok": true.
// Throws CameraError with the reason; a camera's own error code and message are quoted escaped.
nlohmann::json parse_reply_header(std::string_view line);

// The fields of a `capture` reply, checked: size 1..max_image_bytes, crc32, format "jpeg",
// width and height positive, metadata an object if present. Throws CameraError.
CaptureHeader read_capture_header(const nlohmann::json& header, size_t max_image_bytes);

}  // namespace camera
