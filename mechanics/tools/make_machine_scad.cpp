// Build tool: writes machine.scad, the machine profile's numbers as OpenSCAD variables, so that
// the printed gears, platter and camera arm take them from the same file as scanhost and the
// firmware (one source). The profile is read and validated by scanhost's own reader.
#include <fstream>
#include <iostream>
#include <sstream>

#include "profile/machine_profile.h"

namespace {

// The OpenSCAD source: one `machine_*` variable per number the parts use.
std::string machine_scad(const profile::MachineProfile& p, const std::string& source_name) {
  std::ostringstream s;
  s << "// Generated from " << source_name << " by make-machine-scad: do not edit.\n"
    << "machine_gear_motor_teeth = " << p.gear_motor_teeth << ";\n"
    << "machine_gear_platter_teeth = " << p.gear_platter_teeth << ";\n"
    << "machine_platter_diameter = " << p.platter_diameter_mm << ";\n"
    << "machine_max_object_diameter = " << p.max_object_diameter_mm << ";\n"
    << "machine_max_object_height = " << p.max_object_height_mm << ";\n"
    << "machine_camera_distance = " << p.camera_distance_mm << ";\n"
    << "machine_camera_height = " << p.camera_height_mm << ";\n";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make-machine-scad PROFILE.toml OUTPUT.scad\n";
    return 2;
  }
  try {
    const std::string scad = machine_scad(profile::load_profile(argv[1]),
                                          std::filesystem::path(argv[1]).filename().string());
    // Rewrite only on change, so that the parts are not rendered again for nothing.
    std::ifstream existing(argv[2]);
    std::stringstream old;
    old << existing.rdbuf();
    if (old.str() == scad) return 0;
    std::ofstream out(argv[2]);
    out << scad;
    if (!out.flush()) {
      std::cerr << "make-machine-scad: cannot write " << argv[2] << '\n';
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "make-machine-scad: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
