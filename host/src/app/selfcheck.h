// `scanhost selfcheck`: which parts of the scanner and which external tools are present.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace app {

struct CheckItem {
  std::string name;
  bool present = false;
  bool required = false;  // the main job cannot run without it
  std::string detail;     // version, path, or what to install
};

// Inspects this machine: external programs, the firmware image, the reference data, serial ports.
std::vector<CheckItem> run_selfcheck();

// Prints the table; returns 0 when every required item is present, 1 otherwise.
int print_selfcheck(const std::vector<CheckItem>& items, std::ostream& out);

}  // namespace app
