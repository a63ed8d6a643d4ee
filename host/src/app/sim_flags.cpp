#include "app/sim_flags.h"

#include <filesystem>

namespace app {

std::string default_bunny_mesh() {
  return SCANNER_PROJECT_DATA_DIR "/meshes/bunny.ply";
}

void add_simulator_flags(CLI::App& command, SimulatorFlags& flags, const std::string& prefix,
                         const std::string& group) {
  sim::SimOptions& o = flags.options;
  sim::SimCameraOptions& c = o.camera;
  const auto name = [&prefix](const char* flag) { return "--" + prefix + flag; };
  command.add_option(name("speed"), o.speedup, "Simulated seconds per wall-clock second")
      ->check(CLI::Range(0.01, 1000.0))
      ->group(group);
  command
      .add_option(name("firmware"), o.firmware_elf,
                  "Run this AVR .elf in simavr instead of the host-built core")
      ->check(CLI::ExistingFile)
      ->group(group);
  command.add_option(name("seed"), o.seed, "Seed of every random fault")->group(group);
  command
      .add_option(name("drop"), o.serial.drop, "Serial bytes dropped, per byte (both directions)")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  command
      .add_option(name("corrupt"), o.serial.corrupt, "Serial bytes with one bit flipped, per byte")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  command.add_option(name("duplicate"), o.serial.duplicate, "Serial bytes sent twice, per byte")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  command
      .add_option(name("unplug-at"), o.unplug_at_s,
                  "Simulated seconds at which the USB cable is pulled")
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  command.add_option(name("unplug-for"), o.unplug_for_s, "Seconds each unplug lasts (default 2)")
      ->check(CLI::Range(0.0, 3600.0))
      ->group(group);
  command.add_option(name("reset-at"), o.reset_at_s, "Simulated seconds at which the chip resets")
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  command
      .add_option(name("reset-after-steps"), o.reset_after_steps,
                  "Reset the chip once the motor has made this many net steps (mid-move)")
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  command
      .add_option(name("camera-timeout-rate"), c.server.faults.timeout_rate,
                  "Captures never answered, per request")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  command
      .add_option(name("camera-refuse-rate"), c.server.faults.refuse_rate,
                  "Camera connections reset at once, per connection")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  command
      .add_option(name("camera-corrupt-rate"), c.server.faults.corrupt_rate,
                  "Captures with a damaged JPEG")
      ->check(CLI::Range(0.0, 1.0))
      ->group(group);
  command
      .add_option(name("object"), flags.objects,
                  "Objects on the platter: bunny (default), vase, box, ball, plain (low texture)")
      ->check(CLI::IsMember({"bunny", "vase", "box", "ball", "plain"}))
      ->group(group);
  command
      .add_option(name("bunny"), flags.bunny,
                  "The bunny's PLY mesh (default " + default_bunny_mesh() + ")")
      ->group(group);
  command
      .add_option(name("object-scale"), flags.object_scale,
                  "Every object at this fraction of its size (default 1)")
      ->check(CLI::Range(0.05, 2.0))
      ->group(group);
  command
      .add_option(name("platter-tilt"), c.scene.platter_tilt_deg,
                  "The platter's top leans this many degrees off the rotation axis: it wobbles")
      ->check(CLI::Range(-10.0, 10.0))
      ->group(group);
  command
      .add_flag(name("printed-platter"), c.scene.printed_platter,
                "A printed, high-contrast pattern on the platter instead of the rubber mat")
      ->group(group);
  command
      .add_option(name("width"), c.settings.width,
                  "The virtual camera's width (default: the profile's)")
      ->check(CLI::Range(64, 8192))
      ->group(group);
  command
      .add_option(name("height"), c.settings.height,
                  "The virtual camera's height (default: the profile's; or kept in aspect)")
      ->check(CLI::Range(48, 8192))
      ->group(group);
}

sim::SimOptions simulator_options(const SimulatorFlags& flags) {
  sim::SimOptions o = flags.options;
  sim::SimCameraOptions& c = o.camera;
  c.server.faults.seed = o.seed;
  c.scene.bunny_ply = flags.bunny.empty() ? default_bunny_mesh() : flags.bunny;
  c.scene.platter_diameter_mm = static_cast<float>(o.profile.platter_diameter_mm);
  std::vector<std::string> objects = flags.objects;
  if (objects.empty())
    objects.push_back(std::filesystem::exists(c.scene.bunny_ply) ? "bunny" : "vase");
  c.scene.objects.clear();
  const float spacing = 90.0f;
  for (size_t i = 0; i < objects.size(); ++i) {
    sim::PlacedObject placed;
    placed.kind = sim::parse_object_kind(objects[i]);
    const float x = spacing * (static_cast<float>(i) - (objects.size() - 1) / 2.0f);
    placed.offset_mm = Eigen::Vector2f(x, 0);
    placed.scale = flags.object_scale;
    c.scene.objects.push_back(placed);
  }
  return o;
}

}  // namespace app
