#include "app/number_flags.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace app {
namespace {

const CLI::Validator kFinite(
    [](std::string& text) {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || !std::isfinite(value)) {
        return std::string("must be a finite number (is ") + text + ")";
      }
      return std::string();
    },
    "", "finite");

}  // namespace

void refuse_non_finite_numbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    // CLI11 names the type of every float, double and optional<double> option "FLOAT".
    if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(kFinite);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    refuse_non_finite_numbers(*sub);
  }
}

}  // namespace app
