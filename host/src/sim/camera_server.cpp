#include "sim/camera_server.h"

#include <fcntl.h>
#include <openssl/crypto.h>
#include <sys/socket.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <mutex>
#include <random>
#include <system_error>
#include <thread>

#include "camera/network_socket.h"
#include "util/json_input.h"

namespace sim {
namespace pc = proto::camera;
using camera::net::NetError;
using camera::net::Socket;
using nlohmann::json;

namespace {

// A reply: its header line and, for a capture, the image bytes after it.
struct Reply {
  json header;
  std::vector<uint8_t> payload;
  bool never_answer = false;  // the timeout fault
};

json error_reply(const char* code, const std::string& message) {
  return {{"v", pc::kVersion}, {"ok", false}, {"error", code}, {"message", message}};
}

bool same_token(const std::string& a, const std::string& b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace

struct CameraServer::State {
  CameraServerOptions options;
  CaptureFn capture;
  Socket listener;
  int stop_pipe[2] = {-1, -1};
  std::thread acceptor;

  std::mutex workers_mutex;
  struct Worker {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::vector<Worker> workers;

  std::mutex capture_mutex;  // one capture at a time; others are answered `busy`
  mutable std::mutex mutex;  // the fault generator and the counts
  std::mt19937_64 rng;
  CameraServerCounts counts;

  double draw() {
    std::lock_guard<std::mutex> lock(mutex);
    return std::uniform_real_distribution<double>(0, 1)(rng);
  }
  void count(uint64_t CameraServerCounts::*field) {
    std::lock_guard<std::mutex> lock(mutex);
    ++(counts.*field);
  }

  void accept_loop();
  void turn_away(Socket connection, const std::string& why);
  void serve(Socket connection);
  Reply answer(const std::string& line);
  Reply answer_capture(const json& request);
};

void CameraServer::State::accept_loop() {
  for (;;) {
    camera::net::Reader wait(listener.fd(), stop_pipe[0]);
    try {
      if (!wait.wait_readable(1000)) continue;
    } catch (const NetError&) {
      return;  // stopped
    }
    Socket connection(::accept4(listener.fd(), nullptr, nullptr, SOCK_CLOEXEC));
    if (!connection.valid()) {
      // Out of descriptors or memory: the pending connection stays queued, so wait a little
      // instead of spinning on a listener that stays readable.
      try {
        if (camera::net::Reader(stop_pipe[0]).wait_readable(100)) return;
      } catch (const NetError&) {
        return;
      }
      continue;
    }
    count(&CameraServerCounts::connections);
    if (draw() < options.faults.refuse_rate) {
      count(&CameraServerCounts::refused);
      connection.reset();
      continue;
    }
    std::lock_guard<std::mutex> lock(workers_mutex);
    // Finished connections are joined here, so that a long session does not pile threads up.
    workers.erase(std::remove_if(workers.begin(), workers.end(),
                                 [](Worker& w) {
                                   if (!*w.done) return false;
                                   w.thread.join();
                                   return true;
                                 }),
                  workers.end());
    if (workers.size() >= options.max_connections) {
      turn_away(std::move(connection), "too many connections");
      continue;
    }
    auto done = std::make_shared<std::atomic<bool>>(false);
    // Shared, so that the connection outlives a thread that could not be started.
    auto shared = std::make_shared<Socket>(std::move(connection));
    try {
      workers.push_back({std::thread([this, done, shared] {
                           serve(std::move(*shared));
                           *done = true;
                         }),
                         done});
    } catch (const std::system_error&) {
      // No thread to be had: this client is told so; the server goes on.
      turn_away(std::move(*shared), "the camera cannot take another connection now");
    }
  }
}

void CameraServer::State::turn_away(Socket connection, const std::string& why) {
  count(&CameraServerCounts::rejected);
  const std::string text = error_reply(pc::kErrBusy, why).dump() + "\n";
  try {
    camera::net::write_all(connection.fd(), text.data(), text.size(), 100);
  } catch (const NetError&) {
    // The client is gone already.
  }
}

void CameraServer::State::serve(Socket connection) {
  camera::net::Reader reader(connection.fd(), stop_pipe[0]);
  try {
    for (;;) {
      if (!reader.wait_readable(options.idle_timeout_ms)) return;
      std::string line;
      try {
        line = reader.line(pc::kMaxRequestBytes, options.request_timeout_ms);
      } catch (const NetError& e) {
        if (e.kind() != NetError::Kind::kTooLong) return;
        count(&CameraServerCounts::rejected);
        const std::string text = error_reply(pc::kErrBadRequest, e.what()).dump() + "\n";
        camera::net::write_all(connection.fd(), text.data(), text.size(),
                               options.request_timeout_ms);
        return;  // the rest of an overlong line cannot be told from a next request
      }
      count(&CameraServerCounts::requests);
      Reply reply = answer(line);
      if (reply.never_answer) {
        // Hold the connection without a word until the client gives up (or the server stops).
        char ignored[256];
        while (reader.wait_readable(options.idle_timeout_ms)) {
          if (::recv(connection.fd(), ignored, sizeof ignored, MSG_DONTWAIT) <= 0) break;
        }
        return;
      }
      if (!reply.header.value("ok", false)) count(&CameraServerCounts::rejected);
      const std::string text = reply.header.dump() + "\n";
      const uint32_t timeout = pc::kTransferTimeoutMs;
      camera::net::write_all(connection.fd(), text.data(), text.size(), timeout);
      if (!reply.payload.empty()) {
        camera::net::write_all(connection.fd(), reply.payload.data(), reply.payload.size(),
                               timeout);
      }
    }
  } catch (const NetError&) {
    // The client went away or the server stops: nothing more to say on this connection.
  }
}

Reply CameraServer::State::answer(const std::string& line) {
  json request;
  try {
    request = util::parse_json(line, pc::kMaxRequestBytes);
  } catch (const util::JsonInputError&) {
    // answered below as a bad request
  }
  Reply reply;
  if (!request.is_object()) {
    reply.header = error_reply(pc::kErrBadRequest, "the request is not a JSON object");
    return reply;
  }
  const json id = request.contains("id") ? request["id"] : json();
  auto finish = [&](json header) {
    if (!id.is_null()) header["id"] = id;
    reply.header = std::move(header);
    return reply;
  };
  if (!request.contains("v") || !request["v"].is_number_integer()) {
    return finish(error_reply(pc::kErrBadRequest, "\"v\" (protocol version) missing"));
  }
  if (request["v"].get<int64_t>() != pc::kVersion) {
    json e = error_reply(pc::kErrUnsupportedVersion, "this camera speaks version 1");
    e["supported"] = {pc::kVersion};
    return finish(e);
  }
  if (!options.token.empty()) {
    const json token = request.value("token", json());
    if (!token.is_string() || !same_token(token.get<std::string>(), options.token)) {
      return finish(
          error_reply(pc::kErrBadToken, token.is_null() ? "a token is required" : "wrong token"));
    }
  }
  const json op = request.value("op", json());
  if (!op.is_string()) return finish(error_reply(pc::kErrBadRequest, "\"op\" missing"));
  if (op == pc::kOpInfo) {
    return finish({{"v", pc::kVersion},
                   {"ok", true},
                   {"op", pc::kOpInfo},
                   {"name", options.name},
                   {"width", options.width},
                   {"height", options.height},
                   {"formats", {"jpeg"}},
                   {"max_image_bytes", options.max_image_bytes},
                   {"token_required", !options.token.empty()}});
  }
  if (op == pc::kOpCapture) {
    reply = answer_capture(request);
    return finish(reply.header);
  }
  return finish(
      error_reply(pc::kErrUnknownOp, "unknown op '" + op.get<std::string>() + "' (info, capture)"));
}

Reply CameraServer::State::answer_capture(const json& request) {
  Reply reply;
  size_t limit = options.max_image_bytes;
  if (request.contains("max_bytes")) {
    const json& m = request["max_bytes"];
    if (!m.is_number_unsigned() || m.get<uint64_t>() == 0) {
      reply.header = error_reply(pc::kErrBadRequest, "\"max_bytes\" must be a positive integer");
      return reply;
    }
    limit = std::min<uint64_t>(limit, m.get<uint64_t>());
  }
  const double fault = draw();
  if (fault < options.faults.timeout_rate) {
    count(&CameraServerCounts::timeouts);
    reply.never_answer = true;
    return reply;
  }
  std::unique_lock<std::mutex> busy(capture_mutex, std::try_to_lock);
  if (!busy.owns_lock()) {
    reply.header = error_reply(pc::kErrBusy, "another capture is in progress");
    return reply;
  }
  CaptureResult shot;
  try {
    shot = capture();
  } catch (const std::exception& e) {
    reply.header = error_reply(pc::kErrCaptureFailed, e.what());
    return reply;
  }
  count(&CameraServerCounts::captures);
  if (shot.jpeg.size() > limit) {
    reply.header = error_reply(pc::kErrTooLarge,
                               "the image has " + std::to_string(shot.jpeg.size()) +
                                   " bytes, more than the " + std::to_string(limit) + " allowed");
    reply.header["size"] = shot.jpeg.size();
    return reply;
  }
  const uLong crc =
      crc32(crc32(0L, Z_NULL, 0), shot.jpeg.data(), static_cast<uInt>(shot.jpeg.size()));
  if (fault < options.faults.timeout_rate + options.faults.corrupt_rate) {
    count(&CameraServerCounts::corrupted);
    corrupt_jpeg(shot.jpeg, static_cast<uint64_t>(fault * 1e18) ^ options.faults.seed);
  }
  reply.header = {
      {"v", pc::kVersion},        {"ok", true},   {"op", pc::kOpCapture}, {"format", "jpeg"},
      {"size", shot.jpeg.size()}, {"crc32", crc}, {"width", shot.width},  {"height", shot.height},
      {"metadata", shot.metadata}};
  reply.payload = std::move(shot.jpeg);
  return reply;
}

CameraServer::CameraServer(const CameraServerOptions& options, CaptureFn capture)
    : state_(std::make_unique<State>()) {
  const CameraFaults& f = options.faults;
  for (double rate : {f.timeout_rate, f.refuse_rate, f.corrupt_rate}) {
    if (!(rate >= 0 && rate <= 1)) throw std::runtime_error("camera fault rates must be in 0..1");
  }
  if (f.timeout_rate + f.corrupt_rate > 1) {
    throw std::runtime_error("camera timeout and corrupt-JPEG rates add up to more than 1");
  }
  if (!options.token.empty() && options.token.size() > 256) {
    throw std::runtime_error("camera server: the token is longer than 256 bytes");
  }
  if (options.token.empty() && !options.allow_open_network &&
      !camera::net::is_loopback_address(options.bind_address)) {
    throw std::runtime_error("camera server: binding to " + options.bind_address +
                             " without a token would let anyone on that network take pictures");
  }
  state_->options = options;
  state_->capture = std::move(capture);
  state_->rng.seed(f.seed);
  try {
    state_->listener = camera::net::listen_tcp(options.bind_address, options.port);
  } catch (const NetError& e) {
    throw std::runtime_error(std::string("camera server: ") + e.what());
  }
  if (::pipe2(state_->stop_pipe, O_CLOEXEC) != 0) throw std::runtime_error("camera server: pipe");
  state_->acceptor = std::thread([s = state_.get()] { s->accept_loop(); });
}

CameraServer::~CameraServer() {
  const char stop = 1;
  if (::write(state_->stop_pipe[1], &stop, 1) != 1) std::terminate();
  state_->acceptor.join();
  for (auto& w : state_->workers) w.thread.join();
  ::close(state_->stop_pipe[0]);
  ::close(state_->stop_pipe[1]);
}

uint16_t CameraServer::port() const {
  return camera::net::local_port(state_->listener);
}

CameraServerCounts CameraServer::counts() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->counts;
}

void corrupt_jpeg(std::vector<uint8_t>& jpeg, uint64_t seed) {
  if (jpeg.size() < 8) return;
  std::mt19937_64 rng(seed);
  // Start of scan marker: the entropy-coded data follows it.
  size_t sos = 2;
  for (size_t i = 2; i + 1 < jpeg.size(); ++i) {
    if (jpeg[i] == 0xFF && jpeg[i + 1] == 0xDA) {
      sos = i;
      break;
    }
  }
  const size_t begin = sos + (jpeg.size() - sos) / 3, end = std::min(jpeg.size(), begin + 4096);
  for (size_t i = begin; i < end; ++i) jpeg[i] = static_cast<uint8_t>(rng());
  jpeg[jpeg.size() - 2] = 0x00;  // no end-of-image marker: the file was cut short
  jpeg[jpeg.size() - 1] = static_cast<uint8_t>(rng() | 1);
}

}  // namespace sim
