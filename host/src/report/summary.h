// The report's summary: the figures a user reads first (label, value rows), the warnings that
// say what went wrong or looks suspicious, and the one-line verdict the terminal prints too.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/report_data.h"

namespace report {

// Beyond these a shot is called slipped: the board's angle differs from the commanded one, or the
// ring the views lie on puts it elsewhere.
constexpr double kSlipReportedDeg = 0.5;
constexpr double kSlipMeasuredDeg = 1.0;
// A mask that keeps less of its image than this kept almost nothing.
constexpr double kEmptyMaskFraction = 0.01;

struct Summary {
  std::vector<std::pair<std::string, std::string>> rows;
  std::vector<std::string> warnings;
  std::optional<std::string> failure;  // the reconstruction stopped: why
  std::string verdict;                 // one line
};

// `mask_fractions`: per shot (data.shots' order), what its mask kept, when it has one.
Summary summarize(const ReportData& data, const std::vector<std::optional<double>>& mask_fractions);

}  // namespace report
