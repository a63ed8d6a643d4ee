// bench-report: the report of the main job's scan (80 shots of the simulator's bunny, as
// `scripts/scan.sh` takes them): its size, and the seconds to write it against the seconds to
// read what it is made of (the baseline: the same run's read_report_data alone). The scan and its
// reconstruction are made first by the scanhost binary and not timed; a DIR that already holds a
// reconstructed scan is reused. Prints name=value lines.
//
//   bench_report SCANHOST [DIR]   (DIR: /tmp/bench-report-scan)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "report/report.h"
#include "report/report_data.h"
#include "util/process.h"

namespace fs = std::filesystem;

namespace {

constexpr double kTargetMegabytes = 15;  // the issue's: an 80-shot report
constexpr double kTargetSeconds = 5;
constexpr int kRuns = 3;

template <class Work>
double median_seconds(Work work) {
  std::vector<double> times;
  for (int i = 0; i < kRuns; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[kRuns / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_report SCANHOST [DIR]\n");
    return 2;
  }
  const fs::path scan = argc > 2 ? fs::path(argv[2]) : fs::path("/tmp/bench-report-scan");
  const fs::path workspace = scan / "reconstruction";
  if (!fs::is_regular_file(workspace / "metrics.json")) {
    fs::remove_all(scan);
    std::fprintf(stderr, "bench-report: scanning 80 shots of the simulator into %s (minutes)\n",
                 scan.c_str());
    const auto run =
        util::run_process({argv[1], "scan", "--sim", "--images", "80", "--out", scan.string()});
    if (!run || run->exit_code != 0) {
      std::fprintf(stderr, "bench-report: the scan failed:\n%s\n", run ? run->output.c_str() : "");
      return 1;
    }
  }
  report::ReportResult result;
  const double report_seconds =
      median_seconds([&] { result = report::write_report(scan, workspace); });
  const double read_seconds = median_seconds([&] { report::read_report_data(scan, workspace); });
  const double megabytes = double(result.bytes) / 1e6;
  std::printf("report_shots=80\n");
  std::printf("report_megabytes=%.2f\n", megabytes);
  std::printf("report_seconds=%.3f\n", report_seconds);
  std::printf("baseline_read_seconds=%.3f\n", read_seconds);
  std::printf("ratio_report_to_read=%.2f\n", report_seconds / read_seconds);
  std::printf("target_report_megabytes=%.0f\n", kTargetMegabytes);
  std::printf("meets_report_megabytes=%s\n", megabytes <= kTargetMegabytes ? "yes" : "no");
  std::printf("target_report_seconds=%.0f\n", kTargetSeconds);
  std::printf("meets_report_seconds=%s\n", report_seconds <= kTargetSeconds ? "yes" : "no");
  std::printf("verdict=%s\n", result.verdict.c_str());
  return 0;
}
