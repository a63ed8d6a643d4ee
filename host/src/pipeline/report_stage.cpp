#include "pipeline/report_stage.h"

#include <fmt/format.h>

#include <ostream>

#include "pipeline/workspace.h"
#include "report/report.h"

namespace pipeline {
namespace fs = std::filesystem;

namespace {

void print_result(const report::ReportResult& result, std::ostream& out) {
  out << fmt::format("\nreport: {} ({:.1f} MB in {:.1f} s)\n{}\n", result.path.string(),
                     double(result.bytes) / 1e6, result.seconds, result.verdict);
}

}  // namespace

bool write_report_of(const fs::path& input, const fs::path& workspace,
                     const report::PageOptions& page, std::ostream& out) {
  try {
    print_result(report::write_report(input, workspace, page), out);
    return true;
  } catch (const std::exception& e) {
    out << "\nreport not written: " << e.what() << '\n';
    return false;
  }
}

int run_report(const ReportCommand& command, std::ostream& out, std::ostream& err) {
  try {
    const bool scan_folder = fs::is_regular_file(command.input / "scan.json");
    const fs::path workspace = workspace_for(command.input, scan_folder, command.out);
    if (!fs::is_regular_file(workspace / kWorkspaceMarker)) {
      throw std::runtime_error(workspace.string() +
                               " holds no reconstruction: run scanhost reconstruct first");
    }
    print_result(report::write_report(command.input, workspace, command.page), out);
    return 0;
  } catch (const std::exception& e) {
    err << "scanhost report: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace pipeline
