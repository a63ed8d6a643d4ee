// The report's plots as inline SVG: scatter and line charts with axes and ticks, horizontal bar
// charts, histograms. Written here rather than with a charting library: the page must work
// offline and in a test's DOM, and what it needs (points, bars, ticks) is small. Each data point
// is an element of class "point" or "bar" and the <svg> says how many in data-count, so a test
// reads the plot's data from the page.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace report {

struct ChartFrame {
  ChartFrame(std::string id_, std::string title_, std::string x_label_ = {},
             std::string y_label_ = {})
      : id(std::move(id_)),
        title(std::move(title_)),
        x_label(std::move(x_label_)),
        y_label(std::move(y_label_)) {}
  std::string id;  // the <svg>'s id
  std::string title, x_label, y_label;
  int width = 560, height = 320;
  bool equal_axes = false;  // one unit is as long on both axes (a top view)
  std::optional<double> x_min, x_max, y_min, y_max;
};

struct Series {
  std::string name;
  std::string color = "#1f77b4";
  std::vector<Eigen::Vector2d> points;
  bool points_are_data = true;    // false: a guide (a fitted ring, a zero line) drawn as a line
  std::vector<std::string> tips;  // optional: one hover text per point
};

std::string scatter_chart(const ChartFrame& frame, const std::vector<Series>& series);

struct Bar {
  std::string label;
  double value = 0;
  std::string text;  // printed after the bar; the value when empty
};

std::string bar_chart(const ChartFrame& frame, const std::vector<Bar>& bars);

// Counts of `values` in `bins` equal bins over [lo, hi] (values above hi go in the last).
std::string histogram(const ChartFrame& frame, const std::vector<double>& values, int bins,
                      double lo, double hi);

// Tick positions from lo to hi at a 1, 2 or 5 × 10^k step, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target);

// Text made safe for HTML and SVG (& < > " ').
std::string escape_xml(const std::string& text);

}  // namespace report
