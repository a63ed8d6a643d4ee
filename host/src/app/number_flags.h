// One rule for every floating-point flag of every command: CLI11 reads "nan" and "inf" as
// numbers and its range checks pass NaN, so `--sim-unplug-for nan` would be taken.
#pragma once

#include <CLI/CLI.hpp>

namespace app {

// Adds a finite-number check to each FLOAT option of `app` and of all its subcommands.
void refuse_non_finite_numbers(CLI::App& app);

}  // namespace app
