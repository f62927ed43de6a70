#pragma once
// A small SVG chart: one plot area with linear or log axes, polylines and markers, reference
// lines, a legend and a title. Enough for every figure the service draws, readable at 800 px
// wide, with no client-side library. Pure: a Figure in, SVG text out.
//
// The output is tagged for machines as well as people: every series is one
// <g class="series" data-label="..."> and every legend entry one <g class="legend-entry">, so
// tests (and scripts) can count and name what was drawn.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aeroresp::api::plots {

enum class Scale { Linear, Log10 };

struct Axis {
  Axis() = default;
  Axis(std::string label_, std::string unit_, Scale scale_ = Scale::Linear)
      : label(std::move(label_)), unit(std::move(unit_)), scale(scale_) {}

  std::string label;  // the quantity, e.g. "flight time"
  std::string unit;   // shown as "label [unit]"; empty = dimensionless
  Scale scale = Scale::Linear;
  std::optional<double> min, max;  // a fixed range; otherwise the data's, widened to ticks
  bool include_zero = false;       // widen a data range to take in 0 (linear only)
};

enum class SeriesStyle { Line, Markers, LineAndMarkers };
enum class Marker { Circle, Square, Triangle, Diamond };

struct Series {
  Series() = default;
  Series(std::string label_, std::vector<double> x_, std::vector<double> y_, SeriesStyle style_ = SeriesStyle::Line)
      : label(std::move(label_)), x(std::move(x_)), y(std::move(y_)), style(style_) {}

  std::string label;
  std::vector<double> x, y;  // a non-finite value (or <= 0 on a log axis) breaks the line
  SeriesStyle style = SeriesStyle::Line;
  Marker marker = Marker::Circle;
  bool dashed = false;
  std::string color;  // "#rrggbb"; empty = the palette colour of the series' index
};

// A labelled line across the plot at a fixed x (vertical) or y (horizontal).
struct ReferenceLine {
  enum class Orientation { Vertical, Horizontal };
  Orientation orientation = Orientation::Vertical;
  double at = 0.0;
  std::string label;
};

struct Figure {
  std::string title;
  std::string subtitle;
  Axis x, y;
  std::vector<Series> series;
  std::vector<ReferenceLine> reference_lines;
  std::vector<std::string> notes;  // short lines printed under the legend
  // Extra labels along the top edge at x positions (e.g. cumulative probability over a reduced
  // variate), with a caption; none = no top axis.
  std::vector<std::pair<double, std::string>> top_ticks;
  std::string top_label;
  int width = 800;
  int height = 500;
};

// The SVG document (UTF-8, standalone). Throws std::invalid_argument for a series whose x and y
// differ in length or a size too small to hold the plot area.
std::string render_svg(const Figure& figure);

// Axis ticks: a step of 1, 2 or 5 times a power of ten giving about `target` intervals, and the
// range widened to the ticks that enclose [lo, hi].
struct LinearTicks {
  double lo = 0.0, hi = 1.0, step = 1.0;
  std::vector<double> values;
};
LinearTicks nice_linear_ticks(double lo, double hi, int target = 6);

// Decades 10^k enclosing [lo, hi] (both > 0), and the 2..9 multiples between for minor lines.
struct LogTicks {
  double lo = 1.0, hi = 10.0;
  std::vector<double> major, minor;
};
LogTicks log_decade_ticks(double lo, double hi);

// A tick label: as many decimals as the step needs, "-0" shown as "0".
std::string format_tick(double value, double step);

// Text with &, <, >, " and ' replaced by entities; control characters other than tab and newline
// (not allowed in XML 1.0) are dropped.
std::string xml_escape(std::string_view text);

// The default palette, cycled by series index.
const std::vector<std::string>& palette();

}  // namespace aeroresp::api::plots
