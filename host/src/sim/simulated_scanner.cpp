#include "sim/simulated_scanner.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "camera/network_camera.h"
#include "sim/capture_truth.h"
#include "sim/simulator.h"

namespace sim {
namespace {

// Passes captures through and keeps each frame's metadata: the virtual camera's ground truth
// travels there, and the shot that is kept is always the last one captured.
class RecordingCamera : public camera::Camera {
 public:
  RecordingCamera(std::unique_ptr<camera::Camera> inner,
                  std::shared_ptr<std::map<std::string, std::string>> last)
      : inner_(std::move(inner)), last_(std::move(last)) {}
  std::string describe() const override { return inner_->describe(); }
  camera::Frame capture() override {
    last_->clear();
    camera::Frame frame = inner_->capture();
    *last_ = frame.metadata;
    return frame;
  }

 private:
  std::unique_ptr<camera::Camera> inner_;
  std::shared_ptr<std::map<std::string, std::string>> last_;
};

}  // namespace

SimulatedScanner::SimulatedScanner(SimOptions o)
    : last_metadata_(std::make_shared<std::map<std::string, std::string>>()) {
  char dir[] = "/tmp/scanhost-sim-XXXXXX";
  if (::mkdtemp(dir) == nullptr)
    throw std::runtime_error(std::string("mkdtemp: ") + std::strerror(errno));
  link_dir_ = dir;
  o.link = (link_dir_ / "tty").string();  // a replugged pty is another /dev/pts/N: the link follows
  o.camera.server.port = 0;               // any free port: never a phone's, never another scan's
  o.camera.enabled = true;
  try {
    simulator_ = std::make_unique<sim::Simulator>(o);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(link_dir_, ignored);
    throw;
  }
  simulator_->start();
}

SimulatedScanner::~SimulatedScanner() {
  simulator_->stop();
  simulator_.reset();  // removes the link
  std::error_code ignored;
  std::filesystem::remove_all(link_dir_, ignored);
}

std::string SimulatedScanner::port() const {
  return simulator_->link();
}

std::unique_ptr<camera::Camera> SimulatedScanner::camera(int capture_timeout_ms) {
  camera::NetworkCameraOptions options;
  options.port = simulator_->camera_port();
  options.capture_timeout_ms = static_cast<uint32_t>(capture_timeout_ms);
  return std::make_unique<RecordingCamera>(std::make_unique<camera::NetworkCamera>(options),
                                           last_metadata_);
}

void SimulatedScanner::write_object_mesh(const std::filesystem::path& groundtruth_dir) const {
  std::filesystem::create_directories(groundtruth_dir);
  sim::write_object_mesh(simulator_->camera()->scene(), groundtruth_dir / "object.ply");
}

void SimulatedScanner::store_last_capture(const std::filesystem::path& groundtruth_dir,
                                          const std::string& stem) const {
  sim::store_ground_truth(groundtruth_dir, stem, *last_metadata_);
}

std::string SimulatedScanner::fault_summary() const {
  const sim::SimStats s = simulator_->stats();
  const sim::CameraServerCounts c = simulator_->camera_counts();
  std::ostringstream text;
  const auto wire = [&](const char* name, const sim::SerialFaultCounts& w) {
    text << " " << name << " bytes=" << w.bytes << " dropped=" << w.dropped
         << " corrupted=" << w.corrupted << " duplicated=" << w.duplicated;
  };
  text << "simulator:";
  wire("to_board", s.to_board);
  wire("from_board", s.from_board);
  text << " unplugs=" << s.unplugs << " resets=" << s.resets << " captures=" << c.captures
       << " camera_timeouts=" << c.timeouts << " camera_refused=" << c.refused
       << " camera_corrupted=" << c.corrupted;
  return text.str();
}

}  // namespace sim
