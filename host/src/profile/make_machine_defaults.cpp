// Build tool: writes the firmware's default configuration header from the machine profile,
// so that the profile stays the one source of the turntable's numbers.
#include <fstream>
#include <iostream>
#include <sstream>

#include "profile/machine_profile.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make-machine-defaults PROFILE.toml OUTPUT.h\n";
    return 2;
  }
  try {
    const std::string header = profile::firmware_defaults_header(
        profile::load_profile(argv[1]), std::filesystem::path(argv[1]).filename());
    // Rewrite only on change, so that the firmware is not rebuilt for nothing.
    std::ifstream existing(argv[2]);
    std::stringstream old;
    old << existing.rdbuf();
    if (old.str() == header) return 0;
    std::ofstream out(argv[2]);
    out << header;
    if (!out.flush()) {
      std::cerr << "make-machine-defaults: cannot write " << argv[2] << '\n';
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "make-machine-defaults: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
