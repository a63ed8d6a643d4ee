// report.html composed: the header with the verdict, the 3D viewer, the summary and warnings,
// the turntable's plots, the cleanup funnel and the sparse model's error and track histograms,
// the time per stage, and the shots' contact sheet; three.js, the viewer and the style inlined
// (report/assets.h), every picture a data: URI. docs/report.md describes the page.
#pragma once

#include <string>

#include "report/report_data.h"
#include "report/spin.h"
#include "report/summary.h"
#include "report/viewer_payload.h"

namespace report {

struct PageOptions {
  ViewerOptions viewer;
  int tile_size = 480;  // the longest side of each shot's picture, pixels
  bool spin = true;     // spin.webp, drawn beside the report and shown at its top
  SpinOptions spin_options;
};

struct Page {
  std::string html;
  Summary summary;
};

// `spin_webp`: the animated WebP shown in the header, when there is one.
Page render_page(const ReportData& data, const PageOptions& options,
                 const std::string& spin_webp = {});

}  // namespace report
