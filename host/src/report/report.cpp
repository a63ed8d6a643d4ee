#include "report/report.h"

#include <chrono>

#include "report/report_data.h"
#include "scanfolder/scan_writer.h"

namespace report {

ReportResult write_report(const std::filesystem::path& input,
                          const std::filesystem::path& workspace, const PageOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const ReportData data = read_report_data(input, workspace);
  const Page page = render_page(data, options);
  ReportResult result;
  result.path = workspace / "report.html";
  scanfolder::write_file_atomically(result.path, page.html);
  result.verdict = page.summary.verdict;
  result.failed = page.summary.failure.has_value();
  result.bytes = page.html.size();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace report
