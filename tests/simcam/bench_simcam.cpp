// bench-simcam: the virtual camera's cost at the machine profile's resolution (1280x960), on the
// main job's bunny (the vase when the mesh is missing). The renderer's row-span walk against the
// bounding-box walk it replaced (the baseline, same run); all cores against one; a blurred
// exposure; a whole capture (render, noise, JPEG, mask) and 80 of them (the main job's scan);
// a capture over the network camera protocol on loopback against the direct call. Prints
// name=value lines.
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "camera/network_camera.h"
#include "profile/machine_profile.h"
#include "sim/camera_server.h"
#include "sim/render_camera.h"

namespace {

template <class F>
double best_ms(int runs, F&& f) {
  double best = 1e300;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(
        best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count());
  }
  return best;
}

class Turning : public sim::PlatterClock {
 public:
  explicit Turning(double speed) : speed_(speed) {}
  double now_s() const override { return 100; }
  double true_angle_deg(double t) const override { return speed_ * t; }

 private:
  double speed_;
};

}  // namespace

int main() {
  sim::SceneOptions options;
  options.bunny_ply = SCANNER_PROJECT_DATA_DIR "/meshes/bunny.ply";
  const bool bunny = std::filesystem::exists(options.bunny_ply);
  options.objects = {sim::PlacedObject{bunny ? sim::ObjectKind::kBunny : sim::ObjectKind::kVase}};
  sim::Scene scene;
  const double build_ms = best_ms(1, [&] { scene = sim::build_scene(options); });
  const profile::MachineProfile profile = profile::load_profile(SCANNER_MACHINE_PROFILE);
  sim::CameraSettings settings;
  const sim::PinholeCamera cam = sim::make_camera(profile, settings);

  const double spans_ms = best_ms(5, [&] { sim::render(scene, cam, 30, sim::Raster::kSpans); });
  const double box_ms = best_ms(5, [&] { sim::render(scene, cam, 30, sim::Raster::kBoundingBox); });
  double one_ms = 0, one_box_ms = 0;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    one_ms = best_ms(3, [&] { sim::render(scene, cam, 30, sim::Raster::kSpans); });
    one_box_ms = best_ms(3, [&] { sim::render(scene, cam, 30, sim::Raster::kBoundingBox); });
  }
  const Turning moving(90);
  sim::ExposureSettings exposure;
  int samples = 0;
  const double blur_ms = best_ms(
      2, [&] { samples = sim::expose(scene, cam, moving, 1, exposure, 1).exposure.samples; });

  const sim::SteadyPlatter still(0, 0);
  settings.exposure.latency_s = 0;
  settings.exposure.exposure_s = 0;
  sim::VirtualCamera virtual_camera(scene, cam, settings, still);
  size_t jpeg_bytes = 0;
  const double capture_ms = best_ms(3, [&] { jpeg_bytes = virtual_camera.capture().jpeg.size(); });
  sim::CameraServerOptions server_options;
  server_options.port = 0;
  sim::CameraServer server(server_options, [&] { return virtual_camera.capture(); });
  camera::NetworkCameraOptions client;
  client.port = server.port();
  camera::NetworkCamera network(client);
  const double network_ms = best_ms(3, [&] { network.capture(); });

  std::printf("object=%s\n", bunny ? "bunny" : "vase");
  std::printf("image=%dx%d\n", cam.width, cam.height);
  std::printf("scene_build_ms=%.1f\n", build_ms);
  std::printf("render_spans_all_cores_ms=%.1f\n", spans_ms);
  std::printf("render_bounding_box_all_cores_ms=%.1f  (baseline)\n", box_ms);
  std::printf("render_speedup_spans_vs_box=%.2f\n", box_ms / spans_ms);
  std::printf("render_spans_one_core_ms=%.1f\n", one_ms);
  std::printf("render_bounding_box_one_core_ms=%.1f  (baseline)\n", one_box_ms);
  std::printf("render_speedup_spans_vs_box_one_core=%.2f\n", one_box_ms / one_ms);
  std::printf("render_speedup_all_vs_one_core=%.2f\n", one_ms / spans_ms);
  std::printf("exposure_90dps_blurred_ms=%.1f  (%d sub-frames)\n", blur_ms, samples);
  std::printf("capture_direct_ms=%.1f  (jpeg %zu bytes, with mask)\n", capture_ms, jpeg_bytes);
  std::printf("capture_vs_1s_budget=%.2f\n", capture_ms / 1000);
  std::printf("captures_80_s=%.1f\n", capture_ms * 80 / 1000);
  std::printf("capture_network_ms=%.1f\n", network_ms);
  std::printf("network_overhead_ratio=%.3f\n", network_ms / capture_ms);
  return 0;
}
