// What the page's 3D viewer (assets/viewer.js) draws, as one JSON object: the cloud (the sparse
// model's points when there is no dense one) decimated to
// at most `max_points` (positions as 16-bit integers over its bounding box, colours as bytes,
// both base64), the registered views as frustums coloured by their angle error, the mesh.glb's
// bytes, the units. docs/report.md gives the keys.
#pragma once

#include <nlohmann/json.hpp>

#include "report/report_data.h"

namespace report {

struct ViewerOptions {
  size_t max_points = 500000;
  bool mesh = true;  // the mesh.glb too, when there is one
};

nlohmann::json viewer_payload(const ReportData& data, const ViewerOptions& options);

}  // namespace report
