// The network camera client against a hostile camera on 127.0.0.1: a reply nested 100,000
// levels deep, a reply trickled a byte at a time, a camera that never answers while Ctrl-C
// comes, escape sequences in its error text, absurd numbers. And the simulator's camera server
// against too many clients and an open bind.
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "camera/network_camera.h"
#include "camera/network_socket.h"
#include "capture_error.h"
#include "sim/camera_server.h"
#include "util/stop_signal.h"

namespace {

using camera::CameraError;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Accepts one connection, reads the request line, then runs `script` on the socket until it
// returns, the client goes away or the test ends.
class HostileCamera {
 public:
  using Script = std::function<void(int fd, const std::atomic<bool>& done)>;
  explicit HostileCamera(Script script) : listener_(camera::net::listen_tcp("127.0.0.1", 0)) {
    thread_ = std::thread([this, script] {
      if (!camera::net::Reader(listener_.fd()).wait_readable(10000)) return;
      camera::net::Socket client(::accept(listener_.fd(), nullptr, nullptr));
      if (!client.valid()) return;
      try {
        camera::net::Reader(client.fd()).line(proto::camera::kMaxRequestBytes, 5000);
        script(client.fd(), done_);
      } catch (const std::exception&) {
        // the client closed: the script is over
      }
    });
  }
  ~HostileCamera() {
    done_ = true;
    thread_.join();
  }
  uint16_t port() const { return camera::net::local_port(listener_); }

 private:
  camera::net::Socket listener_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

void send_text(int fd, const std::string& text) {
  camera::net::write_all(fd, text.data(), text.size(), 2000);
}

// Sends `text` one byte every `pause`, as long as the client listens.
void trickle(int fd, const std::string& text, std::chrono::milliseconds pause,
             const std::atomic<bool>& done) {
  for (size_t i = 0; !done; i = (i + 1) % text.size()) {
    if (::send(fd, &text[i], 1, MSG_NOSIGNAL) != 1) return;
    std::this_thread::sleep_for(pause);
  }
}

camera::NetworkCamera client_of(const HostileCamera& camera, uint32_t timeout_ms = 1000) {
  camera::NetworkCameraOptions o;
  o.port = camera.port();
  o.capture_timeout_ms = timeout_ms;
  return camera::NetworkCamera(o);
}

using simcam_test::capture_error;

const std::string kGoodHeaderStart =
    R"({"v":1,"ok":true,"op":"capture","format":"jpeg","crc32":1,"width":8,"height":8,)";

TEST(HostileCamera, AReplyNestedDeeperThanTheBoundIsRefusedNotCrashedOn) {
  // 100,000 levels of arrays and 50,000 of objects: each within the header's 256 KiB.
  for (const std::string& open : {std::string("["), std::string("{\"a\":")}) {
    HostileCamera hostile([&](int fd, const std::atomic<bool>&) {
      std::string deep;
      while (deep.size() + open.size() < 250000) deep += open;
      send_text(fd, deep + "\n");
    });
    camera::NetworkCamera cam = client_of(hostile, 5000);
    EXPECT_NE(capture_error(cam).find("nested deeper than 64"), std::string::npos);
  }
  // Metadata nested 100 levels deep inside an otherwise good header: the same.
  HostileCamera metadata([&](int fd, const std::atomic<bool>&) {
    std::string deep = kGoodHeaderStart + R"("size":10,"metadata":)";
    for (int i = 0; i < 100; ++i) deep += "[";
    send_text(fd, deep + "\n");
  });
  camera::NetworkCamera cam = client_of(metadata, 5000);
  EXPECT_NE(capture_error(cam).find("nested deeper"), std::string::npos);
}

TEST(HostileCamera, ATrickledHeaderOrImageEndsAtTheCapturesOneDeadline) {
  const std::string header = R"({"v":1,"ok":true,"op":"capture","format":"jpeg","size":64,)";
  HostileCamera slow_header(
      [&](int fd, const std::atomic<bool>& done) { trickle(fd, header, 150ms, done); });
  const std::string image_header = kGoodHeaderStart + R"("size":100000})" + "\n";
  HostileCamera slow_image([&](int fd, const std::atomic<bool>& done) {
    send_text(fd, image_header);
    trickle(fd, "\xFF\xD8 image bytes ", 150ms, done);  // each pause well under the 5 s limit
  });
  for (const HostileCamera* hostile : {&slow_header, &slow_image}) {
    camera::NetworkCamera cam = client_of(*hostile, 1000);
    const auto start = Clock::now();
    const std::string error = capture_error(cam);
    const auto took = Clock::now() - start;
    EXPECT_NE(error.find("no whole reply within 1000 ms"), std::string::npos) << error;
    EXPECT_GE(took, 900ms);
    EXPECT_LT(took, 3s) << "one deadline for the whole capture, not one per byte";
  }
}

TEST(HostileCamera, CtrlCDuringASilentCaptureInterruptsAtOnce) {
  util::clear_stop();
  HostileCamera silent([](int, const std::atomic<bool>& done) {
    while (!done) std::this_thread::sleep_for(10ms);
  });
  camera::NetworkCamera cam = client_of(silent, 30000);
  std::thread ctrl_c([] {
    std::this_thread::sleep_for(200ms);
    util::request_stop();
  });
  const auto start = Clock::now();
  EXPECT_THROW(cam.capture(), util::Interrupted);
  EXPECT_LT(Clock::now() - start, 2s) << "not at the 30 s deadline";
  ctrl_c.join();
  util::clear_stop();
}

TEST(HostileCamera, ItsErrorTextIsPrintedEscaped) {
  HostileCamera forger([](int fd, const std::atomic<bool>&) {
    send_text(fd, R"({"v":1,"ok":false,"error":"capture_failed\u001b]0;owned\u0007",)"
                  R"("message":"lens\u001b[2J\n[info] scan complete: 80/80 shots\r\u009b31m"})"
                  "\n");
  });
  camera::NetworkCamera cam = client_of(forger);
  const std::string error = capture_error(cam);
  EXPECT_EQ(error.find('\x1b'), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(error.find('\r'), std::string::npos) << error;
  EXPECT_EQ(error.find("\xC2\x9B"), std::string::npos) << "a C1 CSI starts a sequence too";
  EXPECT_NE(error.find(R"(lens\x1B[2J\n[info] scan complete)"), std::string::npos) << error;
}

TEST(HostileCamera, AbsurdSizesAndTypesAreRefused) {
  for (const std::string& size :
       {std::string("1e30"), std::string("-5"), std::string("18446744073709551615"),
        std::string("\"12\""), std::string("0"), std::string("33554433")}) {
    HostileCamera liar([&](int fd, const std::atomic<bool>&) {
      send_text(fd, kGoodHeaderStart + "\"size\":" + size + "}\n");
    });
    camera::NetworkCamera cam = client_of(liar);
    const std::string error = capture_error(cam);
    EXPECT_TRUE(error.find("image bytes") != std::string::npos ||
                error.find("no image size") != std::string::npos)
        << size << ": " << error;
  }
}

sim::CaptureResult no_capture() {
  throw std::runtime_error("not used");
}

TEST(CameraServerLimits, ClientsBeyondTheCapAreTurnedAwayAndTheServerGoesOn) {
  sim::CameraServerOptions o;
  o.port = 0;
  o.max_connections = 2;
  sim::CameraServer server(o, no_capture);
  std::vector<camera::net::Socket> idle;
  for (int i = 0; i < 2; ++i)
    idle.push_back(camera::net::connect_tcp("127.0.0.1", server.port(), 1000));
  std::this_thread::sleep_for(200ms);  // both accepted and served by a thread each
  camera::net::Socket third = camera::net::connect_tcp("127.0.0.1", server.port(), 1000);
  camera::net::Reader reader(third.fd());
  const std::string reply = reader.line(proto::camera::kMaxHeaderBytes, 2000);
  EXPECT_NE(reply.find("\"busy\""), std::string::npos) << reply;
  EXPECT_NE(reply.find("too many connections"), std::string::npos) << reply;
  idle.clear();  // the two go away: a new client is served again
  std::this_thread::sleep_for(200ms);
  camera::NetworkCameraOptions c;
  c.port = server.port();
  EXPECT_EQ(camera::NetworkCamera(c).info().value("ok", false), true);
}

TEST(CameraServerLimits, ABindBeyondLoopbackNeedsATokenOrAnExplicitYes) {
  sim::CameraServerOptions o;
  o.port = 0;
  o.bind_address = "0.0.0.0";
  EXPECT_THROW(sim::CameraServer(o, no_capture), std::runtime_error);
  o.token = "s3cret";
  EXPECT_NO_THROW(sim::CameraServer(o, no_capture));
  o.token.clear();
  o.allow_open_network = true;
  EXPECT_NO_THROW(sim::CameraServer(o, no_capture));
  EXPECT_TRUE(camera::net::is_loopback_address("127.0.0.1"));
  EXPECT_TRUE(camera::net::is_loopback_address("127.4.5.6"));
  EXPECT_TRUE(camera::net::is_loopback_address("::1"));
  EXPECT_FALSE(camera::net::is_loopback_address("0.0.0.0"));
  EXPECT_FALSE(camera::net::is_loopback_address("::"));
  EXPECT_FALSE(camera::net::is_loopback_address("192.168.1.2"));
}

}  // namespace
