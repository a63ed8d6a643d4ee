#include "report/html_page.h"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "report/assets.h"
#include "report/contact_sheet.h"
#include "report/json_field.h"
#include "report/svg_chart.h"
#include "util/base64.h"

namespace report {
using nlohmann::json;

namespace {

// A script's text made safe inside <script>: no "</script" can end it early (outside a string
// or a regular expression, JavaScript has no "</script"; inside, "<\/" means the same).
std::string in_script(std::string_view text) {
  std::string out(text);
  for (size_t i = out.find("</"); i != std::string::npos; i = out.find("</", i + 3)) {
    std::string next = out.substr(i + 2, 6);
    std::transform(next.begin(), next.end(), next.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (next == "script") out.replace(i, 2, "<\\/");
  }
  return out;
}

// JSON inside <script>: every "<" written as \u003c, so that no "</script" or "<!--" in a name
// can end the element or change how the HTML parser reads it (JSON has "<" only in strings).
std::string json_in_script(const json& value) {
  std::string out;
  for (const char c : value.dump()) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

std::string angle_plot(const ReportData& data) {
  Series ring{"ring (sparse model)", "#1f77b4", {}, true, {}};
  Series board{"board", "#ff7f0e", {}, true, {}};
  for (const Shot& shot : data.shots) {
    if (!shot.commanded_deg) continue;
    if (shot.angle_error_deg) {
      ring.points.emplace_back(*shot.commanded_deg, *shot.angle_error_deg);
      ring.tips.push_back(fmt::format("{}: {:.3f}°", shot.name, *shot.angle_error_deg));
    }
    if (shot.record && shot.record->reported_deg) {
      const double error = *shot.record->reported_deg - shot.record->commanded_deg;
      board.points.emplace_back(*shot.commanded_deg, error);
      board.tips.push_back(
          fmt::format("{}: reported {:.3f}°", shot.name, *shot.record->reported_deg));
    }
  }
  ChartFrame frame{"plot-angles", "Measured − commanded angle per shot", "commanded angle (°)",
                   "angle error (°)"};
  std::vector<Series> series;
  if (!ring.points.empty()) series.push_back(ring);
  if (!board.points.empty()) series.push_back(board);
  return series.empty() ? std::string() : scatter_chart(frame, series);
}

std::string ring_plot(const ReportData& data) {
  if (data.views.empty()) return {};
  // From above: the platter frame's x, y; without it the plane of the centres (their two
  // principal directions).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const ViewPose& v : data.views) mean += v.center;
  mean /= double(data.views.size());
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::UnitX(),
                  w = Eigen::Vector3d::UnitY();
  if (!data.frame) {
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const ViewPose& v : data.views)
      scatter += (v.center - mean) * (v.center - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    center = mean, u = eigen.eigenvectors().col(2), w = eigen.eigenvectors().col(1);
  }
  Series cameras{"camera centres", "#1f77b4", {}, true, {}};
  double radius = 0;
  for (const ViewPose& v : data.views) {
    const Eigen::Vector3d d = v.center - center;
    cameras.points.emplace_back(d.dot(u), d.dot(w));
    cameras.tips.push_back(v.name);
    radius += cameras.points.back().norm();
  }
  radius /= double(data.views.size());
  const json& ring = field(data.metrics, "ring");
  if (data.frame && field(ring, "radius").is_number())
    radius = ring["radius"].get<double>() / data.frame->unit_mm;
  Series fitted{"fitted ring", "#2ca02c", {}, false, {}};
  for (int i = 0; i <= 120; ++i) {
    const double a = 2 * M_PI * i / 120;
    fitted.points.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  ChartFrame frame("plot-ring", "Camera centres from above", "x (" + data.units + ")",
                   "y (" + data.units + ")");
  frame.width = frame.height = 420;
  frame.equal_axes = true;
  return scatter_chart(frame, {fitted, cameras});
}

std::string funnel_plot(const json& metrics) {
  const json& dense = field(metrics, "dense");
  if (!dense.is_object()) return {};
  std::vector<Bar> bars{{"fused", double(dense.value("fused_points", 0)), ""}};
  for (const json& step : field(dense, "cleanup"))
    bars.push_back(
        {"after " + step.value("step", std::string()), double(step.value("points_after", 0)), ""});
  return bar_chart({"plot-funnel", "Cleanup: points after each step"}, bars);
}

std::string reprojection_plot(const ReportData& data) {
  if (data.reprojection_errors.empty()) return {};
  std::vector<double> sorted = data.reprojection_errors;
  std::sort(sorted.begin(), sorted.end());
  const double hi = std::max(1e-3, sorted[sorted.size() * 99 / 100]);
  return histogram({"plot-reprojection", "Reprojection error of the sparse points",
                    "error (px; the last bin holds the top 1 %)", "observations"},
                   data.reprojection_errors, 30, 0, hi);
}

std::string track_plot(const ReportData& data) {
  if (data.track_lengths.empty()) return {};
  const int longest =
      std::min(40, *std::max_element(data.track_lengths.begin(), data.track_lengths.end()));
  std::vector<double> lengths(data.track_lengths.begin(), data.track_lengths.end());
  const int bins = std::max(1, longest - 1);
  return histogram(
      {"plot-tracks", "Track length of the sparse points", "images seeing the point", "points"},
      lengths, bins, 1.5, 1.5 + bins);
}

std::string time_plot(const json& metrics) {
  std::vector<Bar> bars;
  for (const json& stage : field(metrics, "stages"))
    bars.push_back({stage.value("name", std::string()), stage.value("seconds", 0.0), ""});
  for (const json& stage : field(field(metrics, "dense"), "stages"))
    bars.push_back({stage.value("name", std::string()), stage.value("seconds", 0.0), ""});
  const json& mesh = field(metrics, "mesh");
  if (mesh.is_object()) bars.push_back({"mesh", mesh.value("seconds", 0.0), ""});
  if (bars.empty()) return {};
  for (Bar& bar : bars) bar.text = fmt::format("{:.1f} s", bar.value);
  return bar_chart({"plot-time", "Time per stage"}, bars);
}

std::string shot_caption(const Shot& shot, const ShotTile& tile) {
  std::string text = fmt::format("<b>{}</b>", escape_xml(shot.name));
  if (shot.commanded_deg) text += fmt::format("<br>{:.2f}°", *shot.commanded_deg);
  if (shot.angle_error_deg) text += fmt::format(" (ring {:+.2f}°)", *shot.angle_error_deg);
  if (shot.record) {
    const scanfolder::ShotRecord& r = *shot.record;
    text += fmt::format("<br>sharpness {:.0f}, exposure {:.0f}/255", r.sharpness, r.mean_level);
    if (r.attempts > 1) text += fmt::format("<br>{} attempts", r.attempts);
    for (const std::string& why : r.rejected) text += "<br>rejected: " + escape_xml(why);
  }
  if (tile.mask_fraction) text += fmt::format("<br>mask {:.1f} %", 100 * *tile.mask_fraction);
  if (!shot.registered) text += "<br><span class=\"bad\">not registered</span>";
  if (!tile.problem.empty())
    text += "<br><span class=\"bad\">" + escape_xml(tile.problem) + "</span>";
  return text;
}

std::string section(const char* id, const char* title, const std::string& body) {
  return fmt::format("<section id=\"{}\"><h2>{}</h2>{}</section>\n", id, title, body);
}

std::string figures(std::initializer_list<std::string> plots) {
  std::string body = "<div class=\"plots\">";
  for (const std::string& plot : plots)
    if (!plot.empty()) body += "<figure>" + plot + "</figure>";
  return body + "</div>";
}

}  // namespace

Page render_page(const ReportData& data, const PageOptions& options, const std::string& spin_webp) {
  std::vector<ShotTile> tiles;
  std::vector<std::optional<double>> mask_fractions;
  for (const Shot& shot : data.shots) {
    tiles.push_back(make_tile(shot.image, shot.mask, options.tile_size));
    mask_fractions.push_back(tiles.back().mask_fraction);
  }
  Page page;
  page.summary = summarize(data, mask_fractions);
  const Summary& s = page.summary;
  const std::string title = data.input.filename().string();

  std::string summary = "<table class=\"summary\">";
  for (const auto& [label, value] : s.rows)
    summary += fmt::format("<tr><th>{}</th><td>{}</td></tr>", escape_xml(label), escape_xml(value));
  summary += "</table>";
  if (s.failure)
    summary += "<p class=\"failure\">The reconstruction did not finish: " + escape_xml(*s.failure) +
               "</p>";
  if (!s.warnings.empty()) {
    summary += "<ul class=\"warnings\">";
    for (const std::string& w : s.warnings) summary += "<li>" + escape_xml(w) + "</li>";
    summary += "</ul>";
  }

  std::string sheet = "<div class=\"sheet\">";
  for (size_t i = 0; i < data.shots.size(); ++i) {
    const Shot& shot = data.shots[i];
    const ShotTile& tile = tiles[i];
    sheet += fmt::format("<figure class=\"shot{}\" data-name=\"{}\">",
                         shot.registered ? "" : " unregistered", escape_xml(shot.name));
    if (!tile.jpeg.empty())
      sheet += fmt::format("<img alt=\"{}\" src=\"data:image/jpeg;base64,{}\">",
                           escape_xml(shot.name), util::base64_encode(tile.jpeg));
    sheet += "<figcaption>" + shot_caption(shot, tile) + "</figcaption></figure>";
  }
  sheet += "</div><div id=\"lightbox\" hidden><img alt=\"\"><p></p></div>";

  const bool has_3d = data.cloud || data.glb || !data.sparse_points.empty();
  std::string viewer;
  if (has_3d) {
    viewer =
        "<div id=\"viewer\"><div id=\"scale-bar\"><span></span><b></b></div></div>"
        "<div class=\"controls\">"
        "<label><input type=\"radio\" name=\"show\" value=\"cloud\" checked> cloud</label>"
        "<label><input type=\"radio\" name=\"show\" value=\"mesh\"> mesh</label>"
        "<label>point size <input id=\"point-size\" type=\"range\" min=\"1\" max=\"8\" "
        "value=\"2\"></label>"
        "<label><input id=\"show-cameras\" type=\"checkbox\" checked> cameras</label>"
        "<label><input id=\"auto-spin\" type=\"checkbox\"> auto-spin</label>"
        "<button id=\"reset-view\" type=\"button\">reset view</button></div>"
        "<p class=\"hint\">Drag to orbit, scroll to zoom, right-drag to pan. Frustums: green on "
        "their commanded angle, red 1° or more off. Axes: x red, y green, z (up) blue.</p>";
    if (!data.cloud && !data.sparse_points.empty())
      viewer +=
          "<p class=\"hint\">There is no dense cloud: these are the sparse model's points.</p>";
  } else {
    viewer = "<p class=\"failure\">No cloud or mesh to show.</p>";
  }

  std::string html;
  html +=
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">";
  html += "<title>Scan report: " + escape_xml(title) + "</title>";
  // First of all scripts, so that an error in any of them is recorded for the page's self-test.
  html +=
      "<script>window.reportErrors=[];window.addEventListener('error',function(e){"
      "window.reportErrors.push(String(e.message));});(function(){var log=console.error;"
      "console.error=function(){window.reportErrors.push(Array.prototype.join.call(arguments,"
      "' '));log.apply(console,arguments);};})();</script>";
  html += "<style>" + std::string(report_css()) + "</style></head><body>\n";
  const char* verdict_class = s.failure ? "fail" : s.warnings.empty() ? "good" : "warn";
  std::string poster;
  if (!spin_webp.empty()) {
    poster = "<img id=\"spin\" alt=\"the result, turning\" src=\"data:image/webp;base64," +
             util::base64_encode(spin_webp) + "\">";
  }
  html +=
      fmt::format("<header>{}<h1>{}</h1><p class=\"verdict {}\" id=\"verdict\">{}</p></header>\n",
                  poster, escape_xml(title), verdict_class, escape_xml(s.verdict));
  html += section("result", "The result", viewer);
  html += section("summary-section", "Summary", summary);
  html += section("turntable", "The turntable", figures({angle_plot(data), ring_plot(data)}));
  html += section("cleanup", "The reconstruction",
                  figures({funnel_plot(data.metrics), reprojection_plot(data), track_plot(data),
                           time_plot(data.metrics)}));
  html += section("shots", "The shots", sheet);
  html += "<pre id=\"selftest\" hidden></pre>\n";
  if (has_3d) {
    html += "<script id=\"viewer-data\" type=\"application/json\">" +
            json_in_script(viewer_payload(data, options.viewer)) + "</script>\n";
    for (const std::string_view script : {three_js(), orbit_controls_js(), gltf_loader_js()})
      html += "<script>" + in_script(script) + "</script>\n";
  }
  html += "<script>" + in_script(viewer_js()) + "</script>\n</body></html>\n";
  page.html = std::move(html);
  return page;
}

}  // namespace report
