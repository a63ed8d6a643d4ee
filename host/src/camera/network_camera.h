// The network camera client (protocol/CAMERA.md): a phone app or the simulator's virtual camera
// reached over TCP. One connection per request, so a camera that restarts or a phone that
// changes network costs one failed capture, never a stuck session.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "camera/camera.h"
#include "protocol/camera_protocol.h"

namespace camera {

struct NetworkCameraOptions {
  std::string host = "127.0.0.1";
  uint16_t port = proto::camera::kDefaultPort;
  std::string token;  // sent when not empty
  size_t max_image_bytes = proto::camera::kDefaultMaxImageBytes;
  uint32_t connect_timeout_ms = proto::camera::kConnectTimeoutMs;
  // One deadline for a whole request: connect, exposure, header and every image byte.
  uint32_t capture_timeout_ms = proto::camera::kCaptureTimeoutMs;
  uint32_t transfer_timeout_ms = proto::camera::kTransferTimeoutMs;  // longest pause in the image
};

// "host:port", "host" (default port) or "[v6addr]:port" into options; throws CameraError.
NetworkCameraOptions parse_camera_address(const std::string& address);

class NetworkCamera : public Camera {
 public:
  explicit NetworkCamera(NetworkCameraOptions options);

  std::string describe() const override;
  // One `capture` request. The frame's metadata holds the reply's metadata (strings as they
  // are, other values as JSON text) plus "width", "height" and "crc32". Throws CameraError
  // naming the camera and what went wrong: refused, timed out, camera error code, image too
  // large, checksum mismatch, not a decodable JPEG of the announced size; util::Interrupted
  // at once when Ctrl-C (util/stop_signal.h) comes during any wait.
  Frame capture() override;
  // The camera's `info` reply (name, width, height, max_image_bytes, token_required, ...).
  nlohmann::json info();

 private:
  struct Exchange;
  Exchange request(const nlohmann::json& request);
  std::string timed_out() const;
  NetworkCameraOptions options_;
  uint64_t next_id_ = 1;
};

}  // namespace camera
