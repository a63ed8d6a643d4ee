// stl-check: the checks every rendered part must pass before it is printed: a closed manifold,
// fitting the print bed, and, for a gear, the number of teeth that the machine profile names.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

#include "profile/machine_profile.h"
#include "stl_mesh.h"

int main(int argc, char** argv) {
  CLI::App app{"Checks a part's STL: closed manifold, fits the bed, gear teeth"};
  std::string stl, profile_path, gear;
  double bed = 220, max_height = 250, tip_band = 0.5;
  app.add_option("stl", stl, "STL file")->required()->check(CLI::ExistingFile);
  app.add_option("--bed", bed, "print bed side, mm (x and y)");
  app.add_option("--max-height", max_height, "printer's build height, mm");
  app.add_option("--profile", profile_path, "machine profile with the gear teeth")
      ->check(CLI::ExistingFile);
  app.add_option("--gear", gear, "which gear of the profile this part is")
      ->check(CLI::IsMember({"motor", "platter"}))
      ->needs("--profile");
  bool platter = false;
  app.add_flag("--platter", platter,
               "a platter sector: its radius must be the profile's diameter / 2")
      ->needs("--profile");
  app.add_option("--tip-band", tip_band, "radial band below the tips where teeth are counted, mm");
  CLI11_PARSE(app, argc, argv);
  if (profile_path.size() && gear.empty() && !platter) {
    std::cerr << "stl-check: --profile needs --gear or --platter\n";
    return 2;
  }
  try {
    const mechanics::Mesh mesh = mechanics::read_stl(stl);
    const mechanics::ManifoldReport report = mechanics::check_manifold(mesh);
    const mechanics::Box box = mechanics::bounding_box(mesh);
    const double size[3] = {box.max[0] - box.min[0], box.max[1] - box.min[1],
                            box.max[2] - box.min[2]};
    std::cout << stl << ": triangles=" << mesh.triangles.size() << ' ' << report.summary()
              << " size=" << size[0] << 'x' << size[1] << 'x' << size[2] << '\n';
    bool ok = true;
    if (!report.closed_manifold()) {
      std::cerr << "not a closed, outward-facing manifold\n";
      ok = false;
    }
    if (size[0] > bed || size[1] > bed || size[2] > max_height || box.min[2] < -1e-6) {
      std::cerr << "does not fit a " << bed << " x " << bed << " x " << max_height
                << " mm build volume standing on z = 0\n";
      ok = false;
    }
    if (!gear.empty()) {
      const profile::MachineProfile p = profile::load_profile(profile_path);
      const int expected = gear == "motor" ? p.gear_motor_teeth : p.gear_platter_teeth;
      const int teeth = mechanics::count_teeth(mesh, tip_band);
      std::cout << "teeth=" << teeth << " profile_" << gear << "_teeth=" << expected << '\n';
      if (teeth != expected) {
        std::cerr << "the part has " << teeth << " teeth, the profile says " << expected << '\n';
        ok = false;
      }
    }
    if (platter) {
      const double want = profile::load_profile(profile_path).platter_diameter_mm / 2;
      const double r = mechanics::max_radius(mesh);
      std::cout << "radius=" << r << " profile_platter_radius=" << want << '\n';
      // The outline is a polygon inscribed in the circle: its corners lie on it.
      if (std::abs(r - want) > 0.05) {
        std::cerr << "the sector's radius is " << r << " mm, the profile says " << want << '\n';
        ok = false;
      }
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "stl-check: " << e.what() << '\n';
    return 1;
  }
}
