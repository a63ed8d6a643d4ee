#include "camera/camera_reply.h"

#include "camera/camera.h"
#include "protocol/camera_protocol.h"
#include "util/json_input.h"
#include "util/printable.h"

namespace camera {
namespace pc = proto::camera;
using nlohmann::json;

namespace {

std::string text_field(const json& header, const char* key, const char* otherwise) {
  const auto it = header.find(key);
  return it != header.end() && it->is_string() ? util::printable(it->get<std::string>(), 200)
                                               : otherwise;
}

// A number in [1, max] of a JSON field, or 0 when it is missing, not an integer or outside.
uint64_t bounded_unsigned(const json& header, const char* key, uint64_t max) {
  const auto it = header.find(key);
  if (it == header.end() || !it->is_number_integer()) return 0;
  if (it->is_number_unsigned()) {
    const uint64_t v = it->get<uint64_t>();
    return v <= max ? v : 0;
  }
  const int64_t v = it->get<int64_t>();
  return v > 0 && static_cast<uint64_t>(v) <= max ? static_cast<uint64_t>(v) : 0;
}

}  // namespace

json parse_reply_header(std::string_view line) {
  json header;
  try {
    header = util::parse_json(line, pc::kMaxHeaderBytes);
  } catch (const util::JsonInputError& e) {
    throw CameraError(std::string("the reply header is unusable: ") + e.what());
  }
  if (!header.is_object()) throw CameraError("the reply header is not a JSON object");
  const auto version = header.find("v");
  if (version == header.end() || !version->is_number_integer() ||
      version->get<int64_t>() != pc::kVersion) {
    throw CameraError("the reply is not protocol version 1");
  }
  const auto ok = header.find("ok");
  if (ok == header.end() || !ok->is_boolean()) throw CameraError("the reply has no \"ok\"");
  if (!ok->get<bool>()) {
    throw CameraError("camera error " + text_field(header, "error", "(no code)") + ": " +
                      text_field(header, "message", ""));
  }
  return header;
}

CaptureHeader read_capture_header(const json& header, size_t max_image_bytes) {
  const auto format = header.find("format");
  if (format == header.end() || !format->is_string() || format->get<std::string>() != "jpeg") {
    throw CameraError("the capture reply's format is not \"jpeg\"");
  }
  const auto size = header.find("size");
  if (size == header.end() || !size->is_number_integer()) {
    throw CameraError("the capture reply has no image size");
  }
  CaptureHeader h;
  h.size = bounded_unsigned(header, "size", max_image_bytes);
  if (h.size == 0) {
    throw CameraError("the camera announces " + util::printable(size->dump(), 40) +
                      " image bytes; 1 to " + std::to_string(max_image_bytes) + " are accepted");
  }
  const auto crc = header.find("crc32");
  if (crc == header.end() || !crc->is_number_unsigned() || crc->get<uint64_t>() > 0xFFFFFFFFu) {
    throw CameraError("the capture reply has no CRC-32 (an unsigned 32-bit number)");
  }
  h.crc32 = static_cast<uint32_t>(crc->get<uint64_t>());
  h.width = static_cast<int>(bounded_unsigned(header, "width", 1u << 16));
  h.height = static_cast<int>(bounded_unsigned(header, "height", 1u << 16));
  if (h.width == 0 || h.height == 0) {
    throw CameraError("the capture reply's width and height are not 1..65536 pixels");
  }
  const auto metadata = header.find("metadata");
  if (metadata != header.end() && !metadata->is_null()) {
    if (!metadata->is_object()) throw CameraError("the capture reply's metadata is not an object");
    for (const auto& [key, value] : metadata->items()) {
      h.metadata[key] = value.is_string() ? value.get<std::string>() : value.dump();
    }
  }
  return h;
}

}  // namespace camera
