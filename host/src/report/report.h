// The scan report written: <workspace>/report.html (and spin.webp, the result turning) from what
// the scan folder (or plain folder of images) and the reconstruction's workspace hold, without
// rerunning anything.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "report/html_page.h"

namespace report {

struct ReportResult {
  std::filesystem::path path;                 // <workspace>/report.html
  std::optional<std::filesystem::path> spin;  // <workspace>/spin.webp, when there was a result
  std::string verdict;                        // the summary's one line
  bool failed = false;                        // the reconstruction did not finish
  uintmax_t bytes = 0;
  double seconds = 0;  // to read everything and write the page
};

// Written atomically. Throws std::runtime_error when `workspace` is not a folder, `input` is
// neither a scan folder nor a folder of images, or the page cannot be written.
ReportResult write_report(const std::filesystem::path& input,
                          const std::filesystem::path& workspace, const PageOptions& options = {});

}  // namespace report
