// The simulator's flags, declared once for both commands that run it: `scanhost sim` (bare,
// `--drop`) and `scanhost scan --sim` (prefixed, `--sim-drop`).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "sim/simulator.h"

namespace app {

struct SimulatorFlags {
  sim::SimOptions options;
  std::vector<std::string> objects;  // bunny, vase, box, plain: side by side on the platter
  std::string bunny;                 // the bunny's PLY mesh; default: the repository's
  float object_scale = 1;            // every object, of its built-in size
};

// The bunny mesh in the repository (data/meshes/bunny.ply).
std::string default_bunny_mesh();

// Adds the shared flags, each named `prefix` + its name, to `command`: speed, firmware, seed,
// serial faults, unplugs, resets, camera faults, the objects, the bunny, the platter, the camera's
// size.
void add_simulator_flags(CLI::App& command, SimulatorFlags& flags, const std::string& prefix,
                         const std::string& group);

// The options with the scene's objects placed from flags.objects (the bunny by default when its
// mesh is there, else the vase) and the fault seed shared with the camera server.
sim::SimOptions simulator_options(const SimulatorFlags& flags);

}  // namespace app
