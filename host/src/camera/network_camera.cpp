#include "camera/network_camera.h"

#include <zlib.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>

#include "camera/camera_reply.h"
#include "camera/network_socket.h"
#include "util/stop_signal.h"

namespace camera {
namespace pc = proto::camera;
using net::NetError;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct NetworkCamera::Exchange {
  net::Socket socket;
  std::unique_ptr<net::Reader> reader;
  json header;
};

NetworkCameraOptions parse_camera_address(const std::string& address) {
  NetworkCameraOptions o;
  std::string host = address, port;
  if (!address.empty() && address.front() == '[') {
    const size_t close = address.find(']');
    if (close == std::string::npos) throw CameraError("camera address '" + address + "': no ']'");
    host = address.substr(1, close - 1);
    if (close + 1 < address.size()) {
      if (address[close + 1] != ':')
        throw CameraError("camera address '" + address + "': bad port");
      port = address.substr(close + 2);
    }
  } else if (const size_t colon = address.rfind(':'); colon != std::string::npos) {
    host = address.substr(0, colon);
    port = address.substr(colon + 1);
  }
  if (host.empty()) throw CameraError("camera address '" + address + "': no host");
  o.host = host;
  if (!port.empty()) {
    size_t used = 0;
    unsigned long p = 0;
    try {
      p = std::stoul(port, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != port.size() || p == 0 || p > 65535) {
      throw CameraError("camera address '" + address + "': port must be 1..65535");
    }
    o.port = static_cast<uint16_t>(p);
  }
  return o;
}

NetworkCamera::NetworkCamera(NetworkCameraOptions options) : options_(std::move(options)) {
  if (options_.max_image_bytes == 0 || options_.max_image_bytes > pc::kImageBytesCeiling) {
    throw CameraError("network camera: the image size limit must be 1 byte to 64 MiB");
  }
}

std::string NetworkCamera::describe() const {
  return "network camera " + options_.host + ":" + std::to_string(options_.port);
}

std::string NetworkCamera::timed_out() const {
  return describe() + ": no answer in time: no whole reply within " +
         std::to_string(options_.capture_timeout_ms) +
         " ms (the deadline of one capture, --camera-timeout-ms)";
}

NetworkCamera::Exchange NetworkCamera::request(const json& request) {
  const std::string who = describe();
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.capture_timeout_ms);
  const auto left = [&](uint32_t limit_ms) {
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return static_cast<uint32_t>(std::clamp<int64_t>(ms, 0, limit_ms));
  };
  Exchange x;
  std::string header;
  try {
    x.socket = net::connect_tcp(options_.host, options_.port, left(options_.connect_timeout_ms),
                                util::stop_fd());
    const std::string line = request.dump() + "\n";
    net::write_all(x.socket.fd(), line.data(), line.size(), left(options_.transfer_timeout_ms),
                   util::stop_fd());
    x.reader = std::make_unique<net::Reader>(x.socket.fd(), util::stop_fd(), deadline);
    // The reader's deadline ends it: the line's own timeout lies beyond it, never first.
    header = x.reader->line(pc::kMaxHeaderBytes, options_.capture_timeout_ms + 1000);
  } catch (const NetError& e) {
    switch (e.kind()) {
      case NetError::Kind::kDeadline:
        throw CameraError(timed_out());
      case NetError::Kind::kStopped:
        throw util::Interrupted();
      case NetError::Kind::kRefused:
        throw CameraError(who + ": connection refused (is the camera app or simulator running?)");
      case NetError::Kind::kReset:
        throw CameraError(who + ": the camera refused the connection (reset)");
      case NetError::Kind::kTimeout:
        throw CameraError(who + ": no answer in time (" + e.what() + ")");
      case NetError::Kind::kClosed:
        throw CameraError(who + ": the camera closed the connection without an answer");
      default:
        throw CameraError(who + ": " + e.what());
    }
  }
  try {
    x.header = parse_reply_header(header);
  } catch (const CameraError& e) {
    throw CameraError(who + ": " + e.what());
  }
  return x;
}

json NetworkCamera::info() {
  json req = {{"v", pc::kVersion}, {"op", pc::kOpInfo}, {"id", next_id_++}};
  if (!options_.token.empty()) req["token"] = options_.token;
  return request(req).header;
}

Frame NetworkCamera::capture() {
  const std::string who = describe();
  json req = {{"v", pc::kVersion},
              {"op", pc::kOpCapture},
              {"id", next_id_++},
              {"max_bytes", options_.max_image_bytes}};
  if (!options_.token.empty()) req["token"] = options_.token;
  Exchange x = request(req);
  CaptureHeader h;
  try {
    h = read_capture_header(x.header, options_.max_image_bytes);
  } catch (const CameraError& e) {
    throw CameraError(who + ": " + e.what());
  }
  Frame frame;
  try {
    frame.encoded = x.reader->bytes(h.size, options_.transfer_timeout_ms);
  } catch (const NetError& e) {
    if (e.kind() == NetError::Kind::kStopped) throw util::Interrupted();
    if (e.kind() == NetError::Kind::kDeadline) throw CameraError(timed_out());
    throw CameraError(who + ": the image transfer broke off: " + e.what());
  }
  const uLong crc =
      crc32(crc32(0L, Z_NULL, 0), frame.encoded.data(), static_cast<uInt>(frame.encoded.size()));
  if (crc != h.crc32) throw CameraError(who + ": corrupt image: CRC-32 mismatch");
  const auto& e = frame.encoded;
  const bool markers = e.size() >= 4 && e[0] == 0xFF && e[1] == 0xD8 && e[e.size() - 2] == 0xFF &&
                       e[e.size() - 1] == 0xD9;
  const cv::Mat decoded = markers ? cv::imdecode(e, cv::IMREAD_UNCHANGED) : cv::Mat();
  if (decoded.empty()) throw CameraError(who + ": corrupt image: not a decodable JPEG");
  if (decoded.cols != h.width || decoded.rows != h.height) {
    throw CameraError(who + ": the JPEG's size differs from the announced width and height");
  }
  frame.extension = ".jpg";
  frame.metadata = std::move(h.metadata);
  frame.metadata["width"] = std::to_string(decoded.cols);
  frame.metadata["height"] = std::to_string(decoded.rows);
  frame.metadata["crc32"] = std::to_string(crc);
  return frame;
}

}  // namespace camera
