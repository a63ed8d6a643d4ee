#include "report/report.h"

#include <chrono>

#include "report/report_data.h"
#include "scanfolder/scan_writer.h"

namespace report {

ReportResult write_report(const std::filesystem::path& input,
                          const std::filesystem::path& workspace, const PageOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const ReportData data = read_report_data(input, workspace);
  ReportResult result;
  std::string spin;
  if (options.spin && (data.mesh || data.cloud)) {
    const std::vector<cv::Mat> frames = data.mesh ? spin_frames(*data.mesh, options.spin_options)
                                                  : spin_frames(*data.cloud, options.spin_options);
    spin = encode_webp_animation(frames, options.spin_options);
    result.spin = workspace / "spin.webp";
    scanfolder::write_file_atomically(*result.spin, spin);
  }
  const Page page = render_page(data, options, spin);
  result.path = workspace / "report.html";
  scanfolder::write_file_atomically(result.path, page.html);
  result.verdict = page.summary.verdict;
  result.failed = page.summary.failure.has_value();
  result.bytes = page.html.size();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace report
