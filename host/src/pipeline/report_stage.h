// The report after a reconstruction (`scanhost reconstruct`, `scanhost scan`) and on its own
// (`scanhost report`): report.html in the workspace (report/report.h), its path and the verdict
// on the terminal.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>

#include "report/html_page.h"

namespace pipeline {

struct ReportCommand {
  std::filesystem::path input;               // scan folder or plain folder of images
  std::optional<std::filesystem::path> out;  // the reconstruction's --out, when it had one
  report::PageOptions page;
};

// Writes the report of what `workspace` holds and prints "report: PATH" and the verdict on
// `out`. A report that cannot be written is said on `out` too and does not throw: the
// reconstruction it follows is not undone by it. Returns whether it was written.
bool write_report_of(const std::filesystem::path& input, const std::filesystem::path& workspace,
                     const report::PageOptions& page, std::ostream& out);

// `scanhost report`: 0 written, 1 not (the reason on `err`).
int run_report(const ReportCommand& command, std::ostream& out, std::ostream& err);

}  // namespace pipeline
