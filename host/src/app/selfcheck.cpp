#include "app/selfcheck.h"

#include <libserialport.h>

#include <filesystem>
#include <iomanip>

#include "protocol/codes.h"
#include "util/process.h"

namespace app {
namespace {

// First line of `argv`'s output that contains `marker`, trimmed; empty when none does.
std::string version_line(const std::vector<std::string>& argv, const std::string& marker) {
  const auto result = util::run_process(argv);
  if (!result) return {};
  size_t start = 0;
  while (start < result->output.size()) {
    size_t end = result->output.find('\n', start);
    if (end == std::string::npos) end = result->output.size();
    const std::string line = result->output.substr(start, end - start);
    if (line.find(marker) != std::string::npos)
      return line.substr(0, line.find_last_not_of(" \r\t") + 1);
    start = end + 1;
  }
  return {};
}

CheckItem program_item(const std::string& program, bool required, const std::string& debian_package,
                       const std::vector<std::string>& version_argv, const std::string& marker) {
  CheckItem item{program, false, required, ""};
  const auto path = util::find_program(program);
  if (!path) {
    item.detail = "not found (Debian package: " + debian_package + ")";
    return item;
  }
  item.present = true;
  const std::string version = version_argv.empty() ? "" : version_line(version_argv, marker);
  item.detail = version.empty() ? *path : version + " (" + *path + ")";
  return item;
}

// `origin` says where a data set comes from; empty for build products.
CheckItem path_item(const std::string& name, const std::filesystem::path& path, bool required,
                    const std::string& hint, const std::string& origin = "") {
  const bool present = std::filesystem::exists(path);
  const std::string where = origin.empty() ? path.string() : path.string() + " (" + origin + ")";
  return {name, present, required, present ? where : where + " missing: " + hint};
}

CheckItem serial_ports_item() {
  sp_port** ports = nullptr;
  CheckItem item{"serial ports", true, false, ""};
  if (sp_list_ports(&ports) != SP_OK) {
    item.present = false;
    item.detail = "libserialport could not enumerate ports";
    return item;
  }
  int count = 0;
  for (sp_port** p = ports; *p != nullptr; ++p) ++count;
  sp_free_port_list(ports);
  item.detail = count == 0 ? "none found: the simulator stands in for the board"
                           : std::to_string(count) + " found (scanhost ports lists them)";
  return item;
}

}  // namespace

std::vector<CheckItem> run_selfcheck() {
  const std::filesystem::path shared = std::filesystem::path(SCANNER_DATA_DIR).lexically_normal();
  const std::filesystem::path own =
      std::filesystem::path(SCANNER_PROJECT_DATA_DIR).lexically_normal();
  return {
      {"protocol", true, true,
       "v" + std::to_string(proto::kProtocolVersion) + " at " + std::to_string(proto::kBaudRate) +
           " baud"},
      program_item("colmap", true, "colmap", {"colmap", "help"}, "COLMAP"),
      program_item("avr-g++", false, "gcc-avr", {"avr-g++", "--version"}, "avr-g++"),
      program_item("avrdude", false, "avrdude", {}, ""),
      program_item("simavr", false, "simavr", {}, ""),
      path_item("firmware image", SCANNER_FIRMWARE_HEX, false, "build with avr-gcc installed"),
      path_item("bunny mesh", own / "meshes/bunny.ply", false,
                "the repository's data/ (the simulator falls back to the vase)",
                "in the repository"),
      path_item("middlebury data", shared / "middlebury/templeSparseRing", false,
                "only tests use it: put it in ../shared/data or set -DSCANNER_DATA_DIR",
                "outside the repository: SCANNER_DATA_DIR"),
      serial_ports_item(),
  };
}

int print_selfcheck(const std::vector<CheckItem>& items, std::ostream& out) {
  bool ok = true;
  for (const CheckItem& item : items) {
    const char* mark = item.present ? "ok     " : (item.required ? "MISSING" : "absent ");
    out << "  " << mark << "  " << std::left << std::setw(16) << item.name << item.detail << '\n';
    if (item.required && !item.present) ok = false;
  }
  out << (ok ? "self-check passed\n" : "self-check failed: install what is MISSING\n");
  return ok ? 0 : 1;
}

}  // namespace app
