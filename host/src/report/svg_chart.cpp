#include "report/svg_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace report {
namespace {

constexpr int kLeft = 62, kRight = 16, kTop = 44, kBottom = 44;

struct Scale {
  double lo, hi;
  int from, to;  // pixels
  double operator()(double v) const { return from + (v - lo) / (hi - lo) * (to - from); }
};

std::string number(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e9 || a < 1e-3) return fmt::format("{:.2g}", v);
  if (a >= 100) return fmt::format("{:.0f}", v);
  return fmt::format("{:.3g}", v);
}

std::string open_svg(const ChartFrame& frame, size_t count) {
  return fmt::format(
      "<svg class=\"chart\" id=\"{}\" data-count=\"{}\" viewBox=\"0 0 {} {}\" "
      "role=\"img\" aria-label=\"{}\"><title>{}</title>"
      "<text class=\"chart-title\" x=\"{}\" y=\"18\">{}</text>",
      escape_xml(frame.id), count, frame.width, frame.height, escape_xml(frame.title),
      escape_xml(frame.title), kLeft, escape_xml(frame.title));
}

std::string axes(const ChartFrame& frame, const Scale& x, const Scale& y, bool x_ticks) {
  std::string svg;
  svg += fmt::format("<g class=\"axes\"><line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>", x.from,
                     y.from, x.to, y.from);
  svg +=
      fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>", x.from, y.from, x.from, y.to);
  if (x_ticks) {
    for (double t : nice_ticks(x.lo, x.hi, 6)) {
      svg += fmt::format(
          "<line class=\"grid\" x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\"/>"
          "<text class=\"tick\" x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>",
          x(t), y.from, y.to, y.from + 16, number(t));
    }
  }
  for (double t : nice_ticks(y.lo, y.hi, 5)) {
    svg += fmt::format(
        "<line class=\"grid\" x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\"/>"
        "<text class=\"tick\" x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>",
        x.from, y(t), x.to, x.from - 6, y(t) + 4, number(t));
  }
  svg += fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                     (x.from + x.to) / 2, frame.height - 6, escape_xml(frame.x_label));
  svg += fmt::format(
      "<text class=\"label\" transform=\"translate(14 {}) rotate(-90)\" "
      "text-anchor=\"middle\">{}</text></g>",
      (y.from + y.to) / 2, escape_xml(frame.y_label));
  return svg;
}

// Widens [lo, hi] a little (and a degenerate one to a unit span) so nothing sits on the frame.
void pad(double& lo, double& hi) {
  if (!(hi > lo)) {
    const double span = std::max(std::abs(lo), 1.0) * 0.1;
    lo -= span;
    hi += span;
    return;
  }
  const double margin = 0.05 * (hi - lo);
  lo -= margin;
  hi += margin;
}

}  // namespace

std::string escape_xml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return {};
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string scatter_chart(const ChartFrame& frame, const std::vector<Series>& series) {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  size_t count = 0;
  for (const Series& s : series) {
    for (const Eigen::Vector2d& p : s.points) {
      x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
      y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
    }
    if (s.points_are_data) count += s.points.size();
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  pad(x_lo, x_hi);
  pad(y_lo, y_hi);
  x_lo = frame.x_min.value_or(x_lo), x_hi = frame.x_max.value_or(x_hi);
  y_lo = frame.y_min.value_or(y_lo), y_hi = frame.y_max.value_or(y_hi);
  Scale x{x_lo, x_hi, kLeft, frame.width - kRight};
  Scale y{y_lo, y_hi, frame.height - kBottom, kTop};
  if (frame.equal_axes) {  // the larger span per pixel for both, centred
    const double per_px =
        std::max((x_hi - x_lo) / (x.to - x.from), (y_hi - y_lo) / (y.from - y.to));
    const double xc = (x_lo + x_hi) / 2, yc = (y_lo + y_hi) / 2;
    x.lo = xc - per_px * (x.to - x.from) / 2, x.hi = xc + per_px * (x.to - x.from) / 2;
    y.lo = yc - per_px * (y.from - y.to) / 2, y.hi = yc + per_px * (y.from - y.to) / 2;
  }
  std::string svg = open_svg(frame, count) + axes(frame, x, y, true);
  int legend_x = frame.width - kRight;
  for (auto s = series.rbegin(); s != series.rend(); ++s) {
    legend_x -= 14 + 7 * static_cast<int>(s->name.size());
    svg += fmt::format(
        "<g class=\"legend\"><rect x=\"{}\" y=\"25\" width=\"10\" height=\"10\" fill=\"{}\"/>"
        "<text x=\"{}\" y=\"34\">{}</text></g>",
        legend_x, s->color, legend_x + 13, escape_xml(s->name));
  }
  for (const Series& s : series) {
    if (!s.points_are_data) {
      std::string path;
      for (const Eigen::Vector2d& p : s.points) {
        path += fmt::format("{}{:.1f},{:.1f}", path.empty() ? "M" : " L", x(p.x()), y(p.y()));
      }
      svg += fmt::format("<path class=\"guide\" d=\"{}\" stroke=\"{}\"/>", path, s.color);
      continue;
    }
    svg += fmt::format("<g class=\"series\" data-series=\"{}\" fill=\"{}\">", escape_xml(s.name),
                       s.color);
    for (size_t i = 0; i < s.points.size(); ++i) {
      const Eigen::Vector2d& p = s.points[i];
      const std::string tip = i < s.tips.size() ? s.tips[i] : number(p.x()) + ", " + number(p.y());
      svg += fmt::format(
          "<circle class=\"point\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\">"
          "<title>{}</title></circle>",
          x(p.x()), y(p.y()), escape_xml(tip));
    }
    svg += "</g>";
  }
  return svg + "</svg>";
}

std::string bar_chart(const ChartFrame& frame, const std::vector<Bar>& bars) {
  constexpr int kLabelWidth = 150, kTextWidth = 130, kRow = 24;
  ChartFrame f = frame;
  f.height = kTop + kRow * static_cast<int>(bars.size()) + 10;
  double hi = 0;
  for (const Bar& b : bars) hi = std::max(hi, b.value);
  if (!(hi > 0)) hi = 1;
  const Scale x{0, hi, kLabelWidth, f.width - kTextWidth};
  std::string svg = open_svg(f, bars.size());
  for (size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const int top = kTop + kRow * static_cast<int>(i);
    svg += fmt::format(
        "<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>"
        "<rect class=\"bar\" x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\">"
        "<title>{}</title></rect><text class=\"tick\" x=\"{:.1f}\" y=\"{}\">{}</text>",
        kLabelWidth - 8, top + 15, escape_xml(b.label), kLabelWidth, top + 3,
        std::max(1.0, x(b.value) - kLabelWidth), kRow - 6,
        escape_xml(b.label + ": " + number(b.value)), x(b.value) + 6, top + 15,
        escape_xml(b.text.empty() ? number(b.value) : b.text));
  }
  return svg + "</svg>";
}

std::string histogram(const ChartFrame& frame, const std::vector<double>& values, int bins,
                      double lo, double hi) {
  bins = std::max(bins, 1);
  if (!(hi > lo)) hi = lo + 1;
  std::vector<size_t> counts(static_cast<size_t>(bins), 0);
  for (const double v : values) {
    if (!std::isfinite(v) || v < lo) continue;
    const double at = (v - lo) / (hi - lo) * bins;
    counts[static_cast<size_t>(std::min<double>(bins - 1, std::floor(at)))]++;
  }
  const size_t top = *std::max_element(counts.begin(), counts.end());
  const Scale x{lo, hi, kLeft, frame.width - kRight};
  const Scale y{0, std::max<double>(1, 1.05 * top), frame.height - kBottom, kTop};
  std::string svg = open_svg(frame, static_cast<size_t>(bins)) + axes(frame, x, y, true);
  const double width = (x.to - x.from) / double(bins);
  for (int i = 0; i < bins; ++i) {
    const double from = lo + (hi - lo) * i / bins, to = lo + (hi - lo) * (i + 1) / bins;
    const size_t n = counts[static_cast<size_t>(i)];
    svg += fmt::format(
        "<rect class=\"bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\">"
        "<title>{}–{}: {}</title></rect>",
        x.from + width * i + 0.5, y(double(n)), std::max(0.5, width - 1), y.from - y(double(n)),
        number(from), number(to), n);
  }
  return svg + "</svg>";
}

}  // namespace report
