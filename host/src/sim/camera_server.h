// The camera side of the network camera protocol (protocol/CAMERA.md): a TCP server that
// answers `info` and `capture` requests from a callback, with the protocol's token, size limit
// and timeouts, and the camera faults of the simulator (no answer, refused connection, corrupt
// JPEG), each at a rate.
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "protocol/camera_protocol.h"

namespace sim {

// What one capture delivered: JPEG bytes, their size in pixels, and metadata for the reply.
struct CaptureResult {
  std::vector<uint8_t> jpeg;
  int width = 0, height = 0;
  nlohmann::json metadata = nlohmann::json::object();
};

// Camera faults, each a probability per capture request (refused: per connection).
struct CameraFaults {
  double timeout_rate = 0;  // the request is read and never answered
  double refuse_rate = 0;   // the connection is accepted and reset at once
  double corrupt_rate = 0;  // the image bytes are damaged after the header was made
  uint64_t seed = 1;        // the faults' random sequence
};

struct CameraServerOptions {
  std::string bind_address = proto::camera::kDefaultBind;  // loopback unless told otherwise
  uint16_t port = proto::camera::kDefaultPort;             // 0: any free port (see port())
  std::string token;                                       // empty: no token required
  // A bind beyond loopback without a token lets anyone on that network trigger the camera:
  // refused unless this is set.
  bool allow_open_network = false;
  std::string name = "scanhost virtual camera";  // the `info` reply's name
  int width = 1280, height = 960;                // the `info` reply's image size
  size_t max_image_bytes = proto::camera::kDefaultMaxImageBytes;
  uint32_t request_timeout_ms = proto::camera::kRequestTimeoutMs;
  uint32_t idle_timeout_ms = proto::camera::kIdleTimeoutMs;
  size_t max_connections = 16;  // more at once are answered `busy` and closed
  CameraFaults faults;
};

// How often each thing happened since the server started.
struct CameraServerCounts {
  uint64_t connections = 0, requests = 0, captures = 0;
  uint64_t timeouts = 0, refused = 0, corrupted = 0, rejected = 0;  // rejected: error replies
};

class CameraServer {
 public:
  // Takes one capture; throws std::exception to answer `capture_failed` with its message.
  using CaptureFn = std::function<CaptureResult()>;

  // Binds and starts serving on a thread of its own. Throws std::runtime_error when the
  // address cannot be bound or the options are invalid.
  CameraServer(const CameraServerOptions& options, CaptureFn capture);
  // Stops serving and closes every connection.
  ~CameraServer();
  CameraServer(const CameraServer&) = delete;
  CameraServer& operator=(const CameraServer&) = delete;

  // The port it listens on (useful with port 0).
  uint16_t port() const;
  CameraServerCounts counts() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Damages a JPEG as a broken camera or link would: a stretch of the entropy-coded data and the
// end-of-image marker overwritten with noise, same length. Deterministic from the seed.
void corrupt_jpeg(std::vector<uint8_t>& jpeg, uint64_t seed);

}  // namespace sim
