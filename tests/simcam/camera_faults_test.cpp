// Each camera fault happens at its rate: many captures, outcomes counted on the client and
// checked against the server's counts and a binomial bound.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/network_camera.h"
#include "sim/camera_server.h"
#include "sim/render_exposure.h"

namespace {

struct Outcomes {
  int ok = 0, timeout = 0, refused = 0, corrupt = 0, other = 0;
};

Outcomes run(const sim::CameraFaults& faults, int n) {
  sim::CameraServerOptions o;
  o.port = 0;
  o.faults = faults;
  const cv::Mat img(60, 80, CV_8UC3, cv::Scalar(10, 200, 90));
  sim::CaptureResult card{sim::encode_jpeg(img, 90), 80, 60, nlohmann::json::object()};
  sim::CameraServer server(o, [&] { return card; });
  camera::NetworkCameraOptions c;
  c.port = server.port();
  c.capture_timeout_ms = 250;  // a normal reply takes a few ms, even on a loaded machine
  camera::NetworkCamera cam(c);
  Outcomes out;
  for (int i = 0; i < n; ++i) {
    try {
      cam.capture();
      ++out.ok;
    } catch (const camera::CameraError& e) {
      const std::string w = e.what();
      if (w.find("no answer in time") != std::string::npos)
        ++out.timeout;
      else if (w.find("refused the connection") != std::string::npos ||
               w.find("closed the connection") != std::string::npos)
        ++out.refused;
      else if (w.find("corrupt image") != std::string::npos)
        ++out.corrupt;
      else {
        ++out.other;
        ADD_FAILURE() << "unexpected error: " << w;
      }
    }
  }
  const sim::CameraServerCounts k = server.counts();
  EXPECT_EQ(k.timeouts, uint64_t(out.timeout));
  EXPECT_EQ(k.refused, uint64_t(out.refused));
  EXPECT_EQ(k.corrupted, uint64_t(out.corrupt));
  return out;
}

// Within five standard deviations of n · rate (a false failure about once in 3.5 million runs).
void expect_rate(int count, int n, double rate, const char* what) {
  const double sd = std::sqrt(n * rate * (1 - rate));
  EXPECT_NEAR(count, n * rate, 5 * sd + 1) << what;
}

TEST(CameraFaults, EachFaultHappensAtItsRate) {
  const int n = 200;
  sim::CameraFaults f;
  f.timeout_rate = 0.1;
  f.refuse_rate = 0.2;
  f.corrupt_rate = 0.3;
  f.seed = 42;
  const Outcomes o = run(f, n);
  EXPECT_EQ(o.other, 0);
  // A refused connection comes before the request, so the others apply to the rest.
  const int reached = n - o.refused;
  expect_rate(o.refused, n, 0.2, "refused");
  expect_rate(o.timeout, reached, 0.1, "timeout");
  expect_rate(o.corrupt, reached, 0.3, "corrupt");
  expect_rate(o.ok, reached, 0.6, "ok");
}

TEST(CameraFaults, NoFaultsByDefaultAndTheSeedRepeatsTheSequence) {
  const Outcomes clean = run(sim::CameraFaults{}, 50);
  EXPECT_EQ(clean.ok, 50);
  sim::CameraFaults f;
  f.corrupt_rate = 0.5;
  f.seed = 9;
  const Outcomes a = run(f, 60), b = run(f, 60);
  EXPECT_EQ(a.corrupt, b.corrupt);
  EXPECT_GT(a.corrupt, 0);
  EXPECT_LT(a.corrupt, 60);
}

}  // namespace
