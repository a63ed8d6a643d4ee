// libFuzzer target: the network camera's reply header (protocol/CAMERA.md) as a camera could send
// it. parse_reply_header() and read_capture_header() may refuse it only with camera::CameraError;
// any other exception, a crash, a hang or a sanitizer report is a finding. What they accept must
// keep the promises their header makes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "camera/camera.h"
#include "camera/camera_reply.h"

namespace {

constexpr size_t kMaxImageBytes = 32u << 20;

void require(bool condition) {
  if (!condition) abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  nlohmann::json header;
  try {
    header = camera::parse_reply_header(line);
  } catch (const camera::CameraError&) {
    return 0;
  }
  require(header.is_object());
  require(header.at("v") == 1 && header.at("ok") == true);
  // The depth bound is what keeps the recursive dump() and comparisons on the stack.
  const std::string text = header.dump();
  require(nlohmann::json::parse(text) == header);
  try {
    const camera::CaptureHeader capture = camera::read_capture_header(header, kMaxImageBytes);
    require(capture.size >= 1 && capture.size <= kMaxImageBytes);
    require(capture.width >= 1 && capture.width <= 65536);
    require(capture.height >= 1 && capture.height <= 65536);
    require(header.at("format") == "jpeg");
  } catch (const camera::CameraError&) {
  }
  return 0;
}
