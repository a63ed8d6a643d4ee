#include "app/scan_sim.h"

#include <stdexcept>

#include "camera/network_camera.h"
#include "sim/ground_truth.h"
#include "sim/simulator.h"

namespace app {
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

sim::ObjectKind object_kind(const SimScanOptions& options) {
  if (!options.object.empty()) return sim::parse_object_kind(options.object);
  return std::filesystem::exists(options.bunny_ply) ? sim::ObjectKind::kBunny : sim::ObjectKind::kVase;
}

}  // namespace

SimulatedScanner::SimulatedScanner(const profile::MachineProfile& profile, const SimScanOptions& options)
    : last_metadata_(std::make_shared<std::map<std::string, std::string>>()) {
  sim::SimOptions o;
  o.profile = profile;
  o.speedup = options.speedup;
  o.camera.enabled = true;
  o.camera.settings.width = options.width;
  o.camera.settings.height = options.height;
  o.camera.scene.bunny_ply = options.bunny_ply;
  o.camera.scene.platter_diameter_mm = static_cast<float>(profile.platter_diameter_mm);
  sim::PlacedObject placed;
  placed.kind = object_kind(options);
  o.camera.scene.objects = {placed};
  simulator_ = std::make_unique<sim::Simulator>(o);
  simulator_->start();
}

SimulatedScanner::~SimulatedScanner() { simulator_->stop(); }

std::string SimulatedScanner::port() const { return simulator_->device(); }

std::unique_ptr<camera::Camera> SimulatedScanner::camera() {
  camera::NetworkCameraOptions options;
  options.port = simulator_->camera_port();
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

}  // namespace app
