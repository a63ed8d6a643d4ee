// The network camera client (camera::NetworkCamera) against the simulator's camera server, over
// real TCP on loopback: info, capture, token, size limits, timeouts, corrupt JPEG, refusals, and
// malformed requests sent by hand.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/network_camera.h"
#include "camera/network_socket.h"
#include "capture_error.h"
#include "sim/camera_server.h"
#include "sim/render_exposure.h"

namespace {

using camera::CameraError;

// A small test card as the server's capture.
sim::CaptureResult test_card() {
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(30, 90, 200));
  cv::circle(img, {80, 60}, 25, cv::Scalar(250, 250, 250), cv::FILLED);
  sim::CaptureResult r;
  r.jpeg = sim::encode_jpeg(img, 90);
  r.width = img.cols;
  r.height = img.rows;
  r.metadata = {{"platter_angle_deg", 12.5}, {"camera", "test card"}};
  return r;
}

sim::CameraServerOptions local_options() {
  sim::CameraServerOptions o;
  o.port = 0;  // any free port
  return o;
}

camera::NetworkCameraOptions client_for(const sim::CameraServer& server) {
  camera::NetworkCameraOptions o;
  o.port = server.port();
  o.capture_timeout_ms = 2000;
  return o;
}

using simcam_test::capture_error;

// One raw request line and the reply header line, as a phone app would see them.
nlohmann::json raw_exchange(uint16_t port, const std::string& line) {
  auto s = camera::net::connect_tcp("127.0.0.1", port, 1000);
  camera::net::write_all(s.fd(), line.data(), line.size(), 1000);
  camera::net::Reader reader(s.fd());
  return nlohmann::json::parse(reader.line(proto::camera::kMaxHeaderBytes, 2000));
}

TEST(NetworkCamera, InfoDescribesTheCamera) {
  sim::CameraServerOptions o = local_options();
  o.name = "bench";
  o.width = 160;
  o.height = 120;
  sim::CameraServer server(o, test_card);
  camera::NetworkCamera cam(client_for(server));
  const nlohmann::json info = cam.info();
  EXPECT_EQ(info["name"], "bench");
  EXPECT_EQ(info["width"], 160);
  EXPECT_EQ(info["token_required"], false);
  EXPECT_EQ(info["max_image_bytes"], proto::camera::kDefaultMaxImageBytes);
  EXPECT_NE(cam.describe().find("127.0.0.1:" + std::to_string(server.port())), std::string::npos);
}

TEST(NetworkCamera, CaptureDeliversTheJpegUnchangedWithItsMetadata) {
  sim::CameraServer server(local_options(), test_card);
  camera::NetworkCamera cam(client_for(server));
  const sim::CaptureResult sent = test_card();
  for (int i = 0; i < 3; ++i) {
    const camera::Frame f = cam.capture();
    EXPECT_EQ(f.encoded, sent.jpeg);
    EXPECT_EQ(f.extension, ".jpg");
    EXPECT_EQ(f.metadata.at("camera"), "test card");
    EXPECT_EQ(std::stod(f.metadata.at("platter_angle_deg")), 12.5);
    EXPECT_EQ(f.metadata.at("width"), "160");
  }
  EXPECT_EQ(server.counts().captures, 3u);
}

TEST(NetworkCamera, TokenIsRequiredWhenTheServerHasOne) {
  sim::CameraServerOptions o = local_options();
  o.token = "s3cret";
  sim::CameraServer server(o, test_card);
  camera::NetworkCameraOptions c = client_for(server);
  camera::NetworkCamera none(c);
  EXPECT_NE(capture_error(none).find("bad_token: a token is required"), std::string::npos);
  c.token = "guess";
  camera::NetworkCamera wrong(c);
  EXPECT_NE(capture_error(wrong).find("bad_token: wrong token"), std::string::npos);
  EXPECT_THROW(wrong.info(), CameraError);
  c.token = "s3cret";
  camera::NetworkCamera right(c);
  EXPECT_EQ(right.info()["token_required"], true);
  EXPECT_FALSE(right.capture().encoded.empty());
  EXPECT_EQ(server.counts().captures, 1u) << "no capture without the token";
}

TEST(NetworkCamera, ImagesAboveEitherLimitAreRefused) {
  const size_t size = test_card().jpeg.size();
  sim::CameraServerOptions o = local_options();
  o.max_image_bytes = size - 1;
  {
    sim::CameraServer server(o, test_card);
    camera::NetworkCamera cam(client_for(server));
    EXPECT_NE(capture_error(cam).find("too_large"), std::string::npos);
  }
  sim::CameraServer server(local_options(), test_card);
  camera::NetworkCameraOptions c = client_for(server);
  c.max_image_bytes = size - 1;
  camera::NetworkCamera cam(c);
  EXPECT_NE(capture_error(cam).find("too_large"), std::string::npos);
  c.max_image_bytes = size;
  camera::NetworkCamera exact(c);
  EXPECT_EQ(exact.capture().encoded.size(), size);
}

TEST(NetworkCamera, SilentCameraTimesOut) {
  sim::CameraServerOptions o = local_options();
  o.faults.timeout_rate = 1;
  sim::CameraServer server(o, test_card);
  camera::NetworkCameraOptions c = client_for(server);
  c.capture_timeout_ms = 300;
  camera::NetworkCamera cam(c);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(capture_error(cam).find("no answer in time"), std::string::npos);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(s, 0.29);
  EXPECT_LT(s, 5) << "the client must give up on its own";
}

TEST(NetworkCamera, ServerClosesAConnectionThatSendsNothing) {
  sim::CameraServerOptions o = local_options();
  o.idle_timeout_ms = 200;
  sim::CameraServer server(o, test_card);
  auto s = camera::net::connect_tcp("127.0.0.1", server.port(), 1000);
  camera::net::Reader reader(s.fd());
  try {
    reader.line(100, 3000);
    FAIL() << "the server answered nothing with something";
  } catch (const camera::net::NetError& e) {
    EXPECT_EQ(e.kind(), camera::net::NetError::Kind::kClosed) << e.what();
  }
}

TEST(NetworkCamera, CorruptJpegIsDetected) {
  sim::CameraServerOptions o = local_options();
  o.faults.corrupt_rate = 1;
  sim::CameraServer server(o, test_card);
  camera::NetworkCamera cam(client_for(server));
  EXPECT_NE(capture_error(cam).find("corrupt image"), std::string::npos);
  // A camera that itself produced a broken file (its checksum covers the broken bytes).
  sim::CameraServer broken(local_options(), [] {
    sim::CaptureResult r = test_card();
    sim::corrupt_jpeg(r.jpeg, 5);
    return r;
  });
  camera::NetworkCamera cam2(client_for(broken));
  EXPECT_NE(capture_error(cam2).find("not a decodable JPEG"), std::string::npos);
}

TEST(NetworkCamera, RefusedConnectionsGiveAClearError) {
  uint16_t port = 0;
  {
    sim::CameraServer gone(local_options(), test_card);
    port = gone.port();
  }
  camera::NetworkCameraOptions c;
  c.port = port;
  camera::NetworkCamera nobody(c);
  EXPECT_NE(capture_error(nobody).find("connection refused"), std::string::npos);

  sim::CameraServerOptions o = local_options();
  o.faults.refuse_rate = 1;
  sim::CameraServer server(o, test_card);
  camera::NetworkCamera cam(client_for(server));
  const std::string e = capture_error(cam);
  EXPECT_TRUE(e.find("refused the connection") != std::string::npos ||
              e.find("closed the connection") != std::string::npos)
      << e;
}

TEST(NetworkCamera, CaptureFailureIsReported) {
  sim::CameraServer server(local_options(),
                           []() -> sim::CaptureResult { throw std::runtime_error("lens cap on"); });
  camera::NetworkCamera cam(client_for(server));
  EXPECT_NE(capture_error(cam).find("capture_failed: lens cap on"), std::string::npos);
}

TEST(NetworkCamera, MalformedRequestsGetErrorCodes) {
  sim::CameraServer server(local_options(), test_card);
  const uint16_t p = server.port();
  EXPECT_EQ(raw_exchange(p, "hello\n")["error"], "bad_request");
  EXPECT_EQ(raw_exchange(p, "{\"op\":\"info\"}\n")["error"], "bad_request");
  EXPECT_EQ(raw_exchange(p, "{\"v\":2,\"op\":\"info\"}\n")["error"], "unsupported_version");
  EXPECT_EQ(raw_exchange(p, "{\"v\":1,\"op\":\"focus\",\"id\":7}\n")["error"], "unknown_op");
  EXPECT_EQ(raw_exchange(p, "{\"v\":1,\"op\":\"focus\",\"id\":7}\n")["id"], 7);
  EXPECT_EQ(raw_exchange(p, "{\"v\":1,\"op\":\"capture\",\"max_bytes\":-3}\n")["error"],
            "bad_request");
  EXPECT_EQ(raw_exchange(p, std::string(proto::camera::kMaxRequestBytes + 10, 'x') + "\n")["error"],
            "bad_request");
  const nlohmann::json ok = raw_exchange(p, "{\"v\":1,\"op\":\"info\",\"id\":\"a\"}\n");
  EXPECT_EQ(ok["ok"], true);
  EXPECT_EQ(ok["id"], "a");
}

TEST(NetworkCamera, AddressesAreParsedAndBadOnesRefused) {
  EXPECT_EQ(camera::parse_camera_address("phone.local:5000").host, "phone.local");
  EXPECT_EQ(camera::parse_camera_address("phone.local:5000").port, 5000);
  EXPECT_EQ(camera::parse_camera_address("10.0.0.7").port, proto::camera::kDefaultPort);
  EXPECT_EQ(camera::parse_camera_address("[::1]:81").host, "::1");
  EXPECT_THROW(camera::parse_camera_address("host:99999"), CameraError);
  EXPECT_THROW(camera::parse_camera_address(":80"), CameraError);
  EXPECT_THROW(camera::parse_camera_address("host:x1"), CameraError);
}

TEST(CameraServer, BindsToLoopbackByDefaultAndRefusesBadRates) {
  EXPECT_EQ(sim::CameraServerOptions().bind_address, "127.0.0.1");
  sim::CameraServerOptions o = local_options();
  o.faults.corrupt_rate = 1.5;
  EXPECT_THROW(sim::CameraServer(o, test_card), std::runtime_error);
  o = local_options();
  o.bind_address = "not-an-address";
  EXPECT_THROW(sim::CameraServer(o, test_card), std::runtime_error);
}

}  // namespace
