#include "report/summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/json_field.h"

namespace report {
using nlohmann::json;

namespace {

std::string shot_list(const std::vector<std::string>& names) {
  std::string text;
  for (size_t i = 0; i < names.size() && i < 6; ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > 6) text += fmt::format(" and {} more", names.size() - 6);
  return text;
}

std::string failure_of(const json& metrics) {
  const json& f = field(metrics, "failure");
  if (!f.is_object()) return {};
  return fmt::format("the {} stage failed: {}", f.value("stage", std::string("reconstruction")),
                     f.value("message", std::string("no reason recorded")));
}

void shot_rows(const ReportData& data, Summary& s) {
  size_t reshot = 0, rejected = 0;
  for (const Shot& shot : data.shots) {
    if (!shot.record) continue;
    reshot += shot.record->attempts > 1;
    rejected += shot.record->rejected.size();
  }
  std::string shots = fmt::format("{} kept", data.shots.size());
  if (data.is_scan_folder)
    shots += fmt::format(", {} re-shot ({} attempts rejected)", reshot, rejected);
  s.rows.emplace_back("Shots", shots);
}

void sparse_rows(const json& m, Summary& s) {
  if (!number_field(m, "registered_images")) return;
  std::string registered = fmt::format("{} of {}", m["registered_images"].get<int>(),
                                       field(m, "images").is_number() ? m["images"].get<int>() : 0);
  if (const auto mapper = number_field(m, "mapper_registered_images"))
    registered += fmt::format(" (the mapper registered {:.0f})", *mapper);
  s.rows.emplace_back("Registered", registered);
  s.rows.emplace_back("Mode", m.value("mode", std::string("?")));
  s.rows.emplace_back("Sparse points",
                      fmt::format("{} (mean track {:.2f} images)", m.value("points", 0),
                                  number_field(m, "mean_track_length").value_or(0)));
  s.rows.emplace_back(
      "Reprojection error",
      fmt::format("{:.3f} px mean", number_field(m, "mean_reprojection_error_px").value_or(0)));
  const json& ring = field(m, "ring");
  if (ring.is_object()) {
    std::string text = fmt::format("{:.2f} % of its radius",
                                   100 * number_field(ring, "rms_residual_ratio").value_or(0));
    if (const auto rms = number_field(ring, "rms_angle_error_deg"))
      text += fmt::format("; angles {:.2f}° RMS, {:.2f}° at most off the commanded ones", *rms,
                          number_field(ring, "max_abs_angle_error_deg").value_or(0));
    s.rows.emplace_back("Camera ring", text);
  }
}

void dense_rows(const ReportData& data, const json& m, Summary& s) {
  const json& dense = field(m, "dense");
  if (dense.is_object()) {
    std::string text = fmt::format("{} fused", dense.value("fused_points", 0));
    for (const json& step : field(dense, "cleanup"))
      text +=
          fmt::format(" → {} {}", step.value("step", std::string()), step.value("points_after", 0));
    s.rows.emplace_back("Dense points", text);
  }
  if (data.cloud && !data.cloud->empty()) {
    Eigen::Vector3f lo = data.cloud->points.front(), hi = lo;
    for (const Eigen::Vector3f& p : data.cloud->points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector3f size = hi - lo;
    s.rows.emplace_back(
        "Size (x × y × z)",
        data.units == "mm"
            ? fmt::format("{:.1f} × {:.1f} × {:.1f} mm", size.x(), size.y(), size.z())
            : fmt::format("{:.3g} × {:.3g} × {:.3g} model units (scale unknown)", size.x(),
                          size.y(), size.z()));
  }
  const json& mesh = field(m, "mesh");
  if (mesh.is_object()) {
    const bool mm = mesh.value("units", std::string()) == "mm";
    s.rows.emplace_back(
        "Mesh",
        fmt::format(
            "{} triangles, {}, {} part{}, volume {}", mesh.value("triangles", 0),
            mesh.value("watertight", false) ? "watertight" : "open", mesh.value("components", 0),
            mesh.value("components", 0) == 1 ? "" : "s",
            mm ? fmt::format("{:.1f} cm³", number_field(mesh, "volume").value_or(0) / 1000)
               : fmt::format("{:.3g} model units³", number_field(mesh, "volume").value_or(0))));
  }
  const json& truth = field(m, "ground_truth");
  if (truth.is_object()) {
    s.rows.emplace_back(
        "Against the true object",
        fmt::format(
            "F-score {:.3f} at τ {:.2f} mm (precision {:.3f}, recall {:.3f}), mean "
            "accuracy {:.2f} mm",
            number_field(truth, "fscore").value_or(0), number_field(truth, "tau").value_or(0),
            number_field(truth, "precision").value_or(0), number_field(truth, "recall").value_or(0),
            number_field(truth, "accuracy_mean").value_or(0)));
  }
  double seconds = number_field(m, "total_seconds").value_or(0) +
                   number_field(dense, "total_seconds").value_or(0) +
                   number_field(mesh, "seconds").value_or(0);
  if (seconds > 0) s.rows.emplace_back("Time", fmt::format("{:.0f} s", seconds));
}

void warnings(const ReportData& data, const std::vector<std::optional<double>>& masks, Summary& s) {
  const json& m = data.metrics;
  std::vector<std::string> slipped, unregistered, empty_masks;
  const bool have_sparse = number_field(m, "registered_images").has_value();
  for (size_t i = 0; i < data.shots.size(); ++i) {
    const Shot& shot = data.shots[i];
    const auto& r = shot.record;
    const bool board_slip =
        r && r->reported_deg && std::abs(*r->reported_deg - r->commanded_deg) > kSlipReportedDeg;
    const bool ring_slip =
        shot.angle_error_deg && std::abs(*shot.angle_error_deg) > kSlipMeasuredDeg;
    if (board_slip || ring_slip) slipped.push_back(shot.name);
    if (have_sparse && !shot.registered) unregistered.push_back(shot.name);
    if (i < masks.size() && masks[i] && *masks[i] < kEmptyMaskFraction)
      empty_masks.push_back(shot.name);
  }
  if (!slipped.empty()) {
    s.warnings.push_back(fmt::format(
        "{} shot{} slipped (board angle over {}° or ring angle over {}° off the commanded one): {}",
        slipped.size(), slipped.size() == 1 ? "" : "s", kSlipReportedDeg, kSlipMeasuredDeg,
        shot_list(slipped)));
  }
  if (!unregistered.empty()) {
    s.warnings.push_back(fmt::format("{} shot{} not registered: {}", unregistered.size(),
                                     unregistered.size() == 1 ? "" : "s", shot_list(unregistered)));
  }
  const auto mapper = number_field(m, "mapper_registered_images");
  const auto registered = number_field(m, "registered_images");
  if (mapper && registered && *mapper < *registered) {
    s.warnings.push_back(
        fmt::format("{:.0f} shots were posed on the ring without the mapper registering them",
                    *registered - *mapper));
  }
  // The sparse stage retries the mapper without its chosen first pair when that gave no model.
  for (const json& stage : field(m, "stages")) {
    if (stage.is_object() && stage.value("name", std::string()) == "mapping-any-pair") {
      s.warnings.push_back(
          "the first pair chosen from the angles gave the mapper no model: it started from a pair "
          "of its own choosing");
    }
  }
  if (!empty_masks.empty()) {
    s.warnings.push_back(fmt::format(
        "{} mask{} kept almost nothing (under {:.0f} % of the image): {}", empty_masks.size(),
        empty_masks.size() == 1 ? "" : "s", 100 * kEmptyMaskFraction, shot_list(empty_masks)));
  }
  const json& mesh = field(m, "mesh");
  if (mesh.is_object() && !mesh.value("watertight", false))
    s.warnings.push_back("the mesh is not watertight: check it before printing");
  for (const std::string& problem : data.problems)
    s.warnings.push_back("could not read " + problem);
}

}  // namespace

Summary summarize(const ReportData& data,
                  const std::vector<std::optional<double>>& mask_fractions) {
  Summary s;
  const json& m = data.metrics;
  s.rows.emplace_back("Object", data.input.filename().string());
  if (data.manifest) {
    s.rows.emplace_back("Scanned", data.manifest->created);
    s.rows.emplace_back("Camera", data.manifest->camera);
    if (!data.manifest->board.empty()) s.rows.emplace_back("Board", data.manifest->board);
  }
  shot_rows(data, s);
  sparse_rows(m, s);
  dense_rows(data, m, s);
  warnings(data, mask_fractions, s);
  const std::string failure = failure_of(m);
  if (!failure.empty())
    s.failure = failure;
  else if (m.is_null())
    s.failure = "no metrics.json: this folder has not been reconstructed";

  if (s.failure) {
    s.verdict = "failed: " + *s.failure;
  } else {
    std::string what = fmt::format("{} of {} shots registered", m.value("registered_images", 0),
                                   data.shots.size());
    if (data.cloud) what += fmt::format(", {} points", data.cloud->size());
    const json& mesh = field(m, "mesh");
    if (mesh.is_object())
      what += mesh.value("watertight", false) ? ", watertight mesh" : ", open mesh";
    else
      what += ", no mesh";
    s.verdict = s.warnings.empty()
                    ? "good: " + what
                    : fmt::format("done with {} warning{}: {}; {}", s.warnings.size(),
                                  s.warnings.size() == 1 ? "" : "s", what, s.warnings.front());
  }
  return s;
}

}  // namespace report
