#include "api/outputs/plots/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace aeroresp::api::plots {
namespace {

constexpr const char* kFont = "DejaVu Sans, Arial, Helvetica, sans-serif";
constexpr double kTickFont = 12.0;
constexpr double kLabelFont = 13.0;
constexpr double kLegendFont = 12.0;
constexpr double kNoteFont = 11.5;
constexpr double kLegendRow = 18.0;
constexpr double kNoteRow = 15.0;
// Pixel coordinates are clamped here: data far outside a fixed range must not print "inf".
constexpr double kPixelLimit = 1.0e6;

// Average advance of a character of the sans fonts above, per unit of font size; a legend laid
// out with it may be a little loose, never overlapping.
double text_width(std::string_view text, double font_size) {
  std::size_t glyphs = 0;
  for (const unsigned char c : text) glyphs += (c & 0xC0) != 0x80;  // count UTF-8 lead bytes
  return 0.62 * font_size * static_cast<double>(glyphs);
}

std::string svg_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", std::clamp(v, -kPixelLimit, kPixelLimit));
  return buffer;
}

std::uint32_t fnv1a(std::string_view text) {
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : text) h = (h ^ c) * 16777619u;
  return h;
}

bool usable(double v, Scale scale) { return std::isfinite(v) && (scale == Scale::Linear || v > 0.0); }

constexpr double kSubtitleFont = 12.5;
constexpr double kSubtitleRow = 15.0;

// The subtitle's lines: one when it fits the width, else two split at the ", " (or space)
// nearest its middle, so a long subtitle (a band's window and a not-converged note) is never cut
// at the figure's edges. Each line is set smaller if it still does not fit (subtitle_font_size).
std::vector<std::string> subtitle_lines(std::string_view subtitle, double width) {
  if (subtitle.empty()) return {};
  if (text_width(subtitle, kSubtitleFont) <= width - 24.0) return {std::string(subtitle)};
  std::size_t best = std::string_view::npos;
  for (const std::string_view separator : {std::string_view(", "), std::string_view(" ")}) {
    for (std::size_t at = subtitle.find(separator); at != std::string_view::npos; at = subtitle.find(separator, at + 1)) {
      const auto distance = [&](std::size_t k) { return k > subtitle.size() / 2 ? k - subtitle.size() / 2 : subtitle.size() / 2 - k; };
      if (best == std::string_view::npos || distance(at) < distance(best)) best = at;
    }
    if (best != std::string_view::npos) {
      const std::string first(subtitle.substr(0, best + (separator == ", " ? 1 : 0)));
      const std::string second(subtitle.substr(best + separator.size()));
      return {first, second};
    }
  }
  return {std::string(subtitle)};
}

double subtitle_font_size(const std::vector<std::string>& lines, double width) {
  double size = kSubtitleFont;
  for (const std::string& line : lines) {
    const double w = text_width(line, kSubtitleFont);
    if (w > width - 24.0) size = std::min(size, kSubtitleFont * (width - 24.0) / w);
  }
  return std::max(size, 7.0);
}

// One axis mapped onto a pixel interval, with its ticks and the labels to print.
struct AxisMap {
  Scale scale = Scale::Linear;
  double lo = 0.0, hi = 1.0;        // data range shown
  double pixel_lo = 0.0, pixel_hi = 1.0;
  std::vector<std::pair<double, std::string>> labelled;  // major ticks
  std::vector<double> minor;
  int exponent = 0;  // linear labels are value / 10^exponent; 0 = none

  double to_pixel(double v) const {
    double u;
    if (scale == Scale::Log10) {
      u = (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    } else {
      u = (v - lo) / (hi - lo);
    }
    return pixel_lo + u * (pixel_hi - pixel_lo);
  }
};

std::string log_label(double v) {
  if (v >= 1e-3 && v < 1e5) return format_tick(v, v);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "1e%d", static_cast<int>(std::lround(std::log10(v))));
  return buffer;
}

AxisMap map_axis(const Axis& axis, std::vector<double> values, double pixel_lo, double pixel_hi) {
  AxisMap map;
  map.scale = axis.scale;
  map.pixel_lo = pixel_lo;
  map.pixel_hi = pixel_hi;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double v : values) {
    if (!usable(v, axis.scale)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (axis.include_zero && axis.scale == Scale::Linear) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  if (axis.min && usable(*axis.min, axis.scale)) lo = *axis.min;
  if (axis.max && usable(*axis.max, axis.scale)) hi = *axis.max;
  if (!(lo <= hi)) {  // no data
    lo = axis.scale == Scale::Log10 ? 1.0 : 0.0;
    hi = axis.scale == Scale::Log10 ? 10.0 : 1.0;
  }
  if (axis.scale == Scale::Log10) {
    if (hi == lo) {
      lo /= 2.0;
      hi *= 2.0;
    }
    const LogTicks ticks = log_decade_ticks(lo, hi);
    map.lo = axis.min ? lo : ticks.lo;
    map.hi = axis.max ? hi : ticks.hi;
    const bool few_decades = std::log10(map.hi / map.lo) <= 2.01;
    for (const double t : ticks.major) map.labelled.emplace_back(t, log_label(t));
    for (const double t : ticks.minor) {
      const double mantissa = t / std::pow(10.0, std::floor(std::log10(t) + 1e-9));
      if (few_decades && (std::abs(mantissa - 2.0) < 1e-6 || std::abs(mantissa - 5.0) < 1e-6)) {
        map.labelled.emplace_back(t, log_label(t));
      } else {
        map.minor.push_back(t);
      }
    }
  } else {
    if (hi == lo) {
      const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
      lo -= pad;
      hi += pad;
    }
    const LinearTicks ticks = nice_linear_ticks(lo, hi);
    map.lo = axis.min ? lo : ticks.lo;
    map.hi = axis.max ? hi : ticks.hi;
    double largest = 0.0;
    for (const double t : ticks.values) largest = std::max(largest, std::abs(t));
    // Very large or small numbers get a common power of ten in the axis label instead.
    if (largest > 0.0 && (largest >= 1e5 || largest < 1e-2)) {
      map.exponent = static_cast<int>(std::floor(std::log10(largest) + 1e-9));
    }
    const double scale = std::pow(10.0, map.exponent);
    for (const double t : ticks.values) {
      if (t < map.lo - 1e-9 * ticks.step || t > map.hi + 1e-9 * ticks.step) continue;
      map.labelled.emplace_back(t, format_tick(t / scale, ticks.step / scale));
    }
  }
  return map;
}

std::string axis_title(const Axis& axis, int exponent) {
  std::string text = xml_escape(axis.label);
  if (!axis.unit.empty()) text += " [" + xml_escape(axis.unit) + "]";
  if (exponent != 0) {
    text += "  (\u00d710<tspan dy=\"-5\" font-size=\"10\">" + std::to_string(exponent) +
            "</tspan><tspan dy=\"5\">)</tspan>";
  }
  return text;
}

struct PixelPoint {
  double x, y;
};

// Keeps, per run of points in the same pixel column, the first, the lowest, the highest and
// the last: the drawn line is unchanged at screen resolution while a long history stays small.
std::vector<PixelPoint> thin_to_columns(const std::vector<PixelPoint>& points) {
  if (points.size() < 8) return points;
  std::vector<PixelPoint> out;
  std::size_t start = 0;
  while (start < points.size()) {
    const long column = std::lround(points[start].x);
    std::size_t end = start;
    std::size_t lowest = start, highest = start;
    while (end + 1 < points.size() && std::lround(points[end + 1].x) == column) {
      ++end;
      if (points[end].y < points[lowest].y) lowest = end;
      if (points[end].y > points[highest].y) highest = end;
    }
    std::vector<std::size_t> keep = {start, lowest, highest, end};
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (const std::size_t k : keep) out.push_back(points[k]);
    start = end + 1;
  }
  return out;
}

std::string marker_svg(Marker marker, double x, double y, const std::string& color) {
  const std::string fill = " fill=\"" + color + "\" stroke=\"#ffffff\" stroke-width=\"0.8\"";
  switch (marker) {
    case Marker::Circle:
      return "<circle cx=\"" + svg_number(x) + "\" cy=\"" + svg_number(y) + "\" r=\"3.6\"" + fill + "/>";
    case Marker::Square:
      return "<rect x=\"" + svg_number(x - 3.3) + "\" y=\"" + svg_number(y - 3.3) +
             "\" width=\"6.6\" height=\"6.6\"" + fill + "/>";
    case Marker::Triangle:
      return "<path d=\"M" + svg_number(x) + " " + svg_number(y - 4.4) + "L" + svg_number(x + 4.0) + " " +
             svg_number(y + 3.0) + "L" + svg_number(x - 4.0) + " " + svg_number(y + 3.0) + "Z\"" + fill + "/>";
    case Marker::Diamond:
      return "<path d=\"M" + svg_number(x) + " " + svg_number(y - 4.6) + "L" + svg_number(x + 4.0) + " " +
             svg_number(y) + "L" + svg_number(x) + " " + svg_number(y + 4.6) + "L" + svg_number(x - 4.0) + " " +
             svg_number(y) + "Z\"" + fill + "/>";
  }
  return "";
}

std::string text_element(double x, double y, std::string_view anchor, double size,
                         const std::string& escaped, std::string_view extra = "") {
  std::string out = "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" text-anchor=\"" +
                    std::string(anchor) + "\" font-size=\"" + svg_number(size) + "\"";
  if (!extra.empty()) out += " " + std::string(extra);
  return out + ">" + escaped + "</text>\n";
}

}  // namespace

const std::vector<std::string>& palette() {
  // Distinguishable in print and for the common colour-vision deficiencies (Okabe-Ito order).
  static const std::vector<std::string> colors = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                                  "#e69f00", "#56b4e9", "#000000", "#f0e442"};
  return colors;
}

LinearTicks nice_linear_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || target < 1) {
    throw std::invalid_argument("nice_linear_ticks needs a finite range and a positive target");
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * power;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw * 0.999) {
      step = m * power;
      break;
    }
  }
  LinearTicks ticks;
  ticks.step = step;
  const double first = std::floor(lo / step + 1e-9);
  const double last = std::ceil(hi / step - 1e-9);
  ticks.lo = first * step;
  ticks.hi = last * step;
  for (double k = first; k <= last + 0.5; k += 1.0) {
    const double v = k * step;
    ticks.values.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

LogTicks log_decade_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !(hi > 0.0) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("log_decade_ticks needs a positive, finite range");
  }
  if (hi < lo) std::swap(lo, hi);
  const int first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (last == first) ++last;
  LogTicks ticks;
  ticks.lo = std::pow(10.0, first);
  ticks.hi = std::pow(10.0, last);
  for (int k = first; k <= last; ++k) {
    const double decade = std::pow(10.0, k);
    ticks.major.push_back(decade);
    if (k == last) break;
    for (int m = 2; m <= 9; ++m) ticks.minor.push_back(m * decade);
  }
  return ticks;
}

std::string format_tick(double value, double step) {
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step)) {
    decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 8);
  }
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') break;
        out += c;
    }
  }
  return out;
}

namespace {

// Where everything goes: the legend's entries wrap into rows under the x-axis title (they never
// cover the data), the notes below them, and the plot area is what is left.
struct LegendEntry {
  std::size_t series;
  double x, y;
};

struct FigureLayout {
  double plot_left = 0.0, plot_right = 0.0, plot_top = 0.0, plot_bottom = 0.0;
  std::vector<LegendEntry> legend;
  int legend_rows = 0;
  AxisMap xmap, ymap;
  std::string clip_id;
};

FigureLayout layout_figure(const Figure& figure) {
  for (const Series& s : figure.series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("series '" + s.label + "' has " + std::to_string(s.x.size()) +
                                  " x values and " + std::to_string(s.y.size()) + " y values");
    }
  }
  FigureLayout layout;
  const double width = figure.width, height = figure.height;
  const double left = 84.0, right = 26.0;
  const double top = 58.0 + (figure.top_ticks.empty() ? 0.0 : 34.0) +
                     kSubtitleRow * std::max<double>(0.0, static_cast<double>(subtitle_lines(figure.subtitle, width).size()) - 1.0);
  const double legend_width = width - left - right;
  double cursor = 0.0;
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    if (figure.series[i].label.empty()) continue;
    const double w = 30.0 + text_width(figure.series[i].label, kLegendFont) + 18.0;
    if (layout.legend_rows == 0 || (cursor + w > legend_width && cursor > 0.0)) {
      ++layout.legend_rows;
      cursor = 0.0;
    }
    layout.legend.push_back({i, cursor, static_cast<double>(layout.legend_rows - 1)});
    cursor += w;
  }
  const double bottom =
      46.0 + layout.legend_rows * kLegendRow + static_cast<double>(figure.notes.size()) * kNoteRow + 12.0;
  layout.plot_left = left;
  layout.plot_right = width - right;
  layout.plot_top = top;
  layout.plot_bottom = height - bottom;
  if (layout.plot_right - layout.plot_left < 100.0 || layout.plot_bottom - layout.plot_top < 80.0) {
    throw std::invalid_argument("the figure is too small for its plot area, legend and notes");
  }

  // Every series' values at once, without the spare capacity of growing (a history of 10^5
  // samples in three series is 5 MB of them); handed on, not copied.
  std::size_t points = figure.reference_lines.size();
  for (const Series& s : figure.series) points += s.x.size();
  std::vector<double> xs, ys;
  xs.reserve(points);
  ys.reserve(points);
  for (const Series& s : figure.series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    // y values whose x is unusable are not drawn, so they must not stretch the range either.
    for (std::size_t k = 0; k < s.y.size(); ++k) {
      if (usable(s.x[k], figure.x.scale)) ys.push_back(s.y[k]);
    }
  }
  for (const ReferenceLine& line : figure.reference_lines) {
    (line.orientation == ReferenceLine::Orientation::Vertical ? xs : ys).push_back(line.at);
  }
  layout.xmap = map_axis(figure.x, std::move(xs), layout.plot_left, layout.plot_right);
  layout.ymap = map_axis(figure.y, std::move(ys), layout.plot_bottom, layout.plot_top);
  layout.clip_id = "plot-area-" + std::to_string(fnv1a(figure.title + "\n" + figure.subtitle) % 100000000u);
  return layout;
}

std::string series_color(const Figure& figure, std::size_t i) {
  const std::vector<std::string>& colors = palette();
  const Series& s = figure.series[i];
  return s.color.empty() ? colors[i % colors.size()] : s.color;
}

// The document's head: background, the plot area's clip path, title and subtitle.
void draw_header(const Figure& figure, const FigureLayout& layout, std::string& svg) {
  const double width = figure.width, height = figure.height;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(width) + "\" height=\"" +
         svg_number(height) + "\" viewBox=\"0 0 " + svg_number(width) + " " + svg_number(height) +
         "\" font-family=\"" + std::string(kFont) + "\">\n";
  svg += "<title>" + xml_escape(figure.title) + "</title>\n";
  svg += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" + svg_number(width) + "\" height=\"" +
         svg_number(height) + "\" fill=\"#ffffff\"/>\n";
  // The clip leaves a marker's width around the frame, so points on the edge show whole.
  constexpr double kMarkerRoom = 6.0;
  svg += "<defs><clipPath id=\"" + layout.clip_id + "\"><rect x=\"" + svg_number(layout.plot_left - kMarkerRoom) + "\" y=\"" +
         svg_number(layout.plot_top - kMarkerRoom) + "\" width=\"" + svg_number(layout.plot_right - layout.plot_left + 2 * kMarkerRoom) +
         "\" height=\"" + svg_number(layout.plot_bottom - layout.plot_top + 2 * kMarkerRoom) + "\"/></clipPath></defs>\n";
  // A long title is set smaller rather than cut at the edges (bold glyphs are ~0.66 em wide).
  const double title_glyphs = std::max(1.0, text_width(figure.title, 1.0) / 0.62);
  const double title_size = std::clamp((width - 24.0) / (0.66 * title_glyphs), 11.0, 17.0);
  svg += text_element(width / 2, 25, "middle", title_size, xml_escape(figure.title),
                      "class=\"title\" font-weight=\"bold\" fill=\"#111111\"");
  const std::vector<std::string> lines = subtitle_lines(figure.subtitle, width);
  const double size = subtitle_font_size(lines, width);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    svg += text_element(width / 2, 44 + kSubtitleRow * static_cast<double>(i), "middle", size, xml_escape(lines[i]),
                        "class=\"subtitle\" fill=\"#444444\"");
  }
}

void draw_grid(const Figure& figure, const FigureLayout& layout, std::string& svg) {
  const AxisMap &xmap = layout.xmap, &ymap = layout.ymap;
  svg += "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n";
  for (const double t : xmap.minor) {
    const double px = xmap.to_pixel(t);
    svg += "<line x1=\"" + svg_number(px) + "\" y1=\"" + svg_number(layout.plot_top) + "\" x2=\"" + svg_number(px) +
           "\" y2=\"" + svg_number(layout.plot_bottom) + "\" stroke=\"#f1f1f1\"/>\n";
  }
  for (const double t : ymap.minor) {
    const double py = ymap.to_pixel(t);
    svg += "<line x1=\"" + svg_number(layout.plot_left) + "\" y1=\"" + svg_number(py) + "\" x2=\"" +
           svg_number(layout.plot_right) + "\" y2=\"" + svg_number(py) + "\" stroke=\"#f1f1f1\"/>\n";
  }
  for (const auto& [t, label] : xmap.labelled) {
    const double px = xmap.to_pixel(t);
    svg += "<line x1=\"" + svg_number(px) + "\" y1=\"" + svg_number(layout.plot_top) + "\" x2=\"" + svg_number(px) +
           "\" y2=\"" + svg_number(layout.plot_bottom) + "\"/>\n";
  }
  for (const auto& [t, label] : ymap.labelled) {
    const double py = ymap.to_pixel(t);
    svg += "<line x1=\"" + svg_number(layout.plot_left) + "\" y1=\"" + svg_number(py) + "\" x2=\"" +
           svg_number(layout.plot_right) + "\" y2=\"" + svg_number(py) + "\"/>\n";
  }
  svg += "</g>\n";
  // A zero line on a linear y axis that crosses zero: the responses swing about it.
  if (figure.y.scale == Scale::Linear && ymap.lo < 0.0 && ymap.hi > 0.0) {
    const double py = ymap.to_pixel(0.0);
    svg += "<line class=\"zero\" x1=\"" + svg_number(layout.plot_left) + "\" y1=\"" + svg_number(py) +
           "\" x2=\"" + svg_number(layout.plot_right) + "\" y2=\"" + svg_number(py) +
           "\" stroke=\"#9a9a9a\" stroke-width=\"1\"/>\n";
  }
}

// Tick labels and titles of the x, y and (where given) top axes.
void draw_axes(const Figure& figure, const FigureLayout& layout, std::string& svg) {
  const AxisMap &xmap = layout.xmap, &ymap = layout.ymap;
  svg += "<g class=\"x-axis\" fill=\"#222222\">\n";
  for (const auto& [t, label] : xmap.labelled) {
    svg += text_element(xmap.to_pixel(t), layout.plot_bottom + 17, "middle", kTickFont, xml_escape(label));
  }
  svg += text_element((layout.plot_left + layout.plot_right) / 2, layout.plot_bottom + 37, "middle", kLabelFont,
                      axis_title(figure.x, xmap.exponent), "class=\"axis-label\"");
  svg += "</g>\n<g class=\"y-axis\" fill=\"#222222\">\n";
  for (const auto& [t, label] : ymap.labelled) {
    svg += text_element(layout.plot_left - 7, ymap.to_pixel(t) + 4, "end", kTickFont, xml_escape(label));
  }
  const double ymid = (layout.plot_top + layout.plot_bottom) / 2;
  svg += text_element(18, ymid, "middle", kLabelFont, axis_title(figure.y, ymap.exponent),
                      "class=\"axis-label\" transform=\"rotate(-90 18 " + svg_number(ymid) + ")\"");
  svg += "</g>\n";
  if (figure.top_ticks.empty()) return;
  svg += "<g class=\"top-axis\" fill=\"#222222\">\n";
  for (const auto& [t, label] : figure.top_ticks) {
    if (t < std::min(xmap.lo, xmap.hi) || t > std::max(xmap.lo, xmap.hi)) continue;
    const double px = xmap.to_pixel(t);
    svg += "<line x1=\"" + svg_number(px) + "\" y1=\"" + svg_number(layout.plot_top) + "\" x2=\"" +
           svg_number(px) + "\" y2=\"" + svg_number(layout.plot_top - 5) + "\" stroke=\"#222222\"/>\n";
    svg += text_element(px, layout.plot_top - 8, "middle", 11, xml_escape(label));
  }
  svg += text_element((layout.plot_left + layout.plot_right) / 2, layout.plot_top - 24, "middle", 12,
                      xml_escape(figure.top_label), "class=\"axis-label\"");
  svg += "</g>\n";
}

void draw_reference_lines(const Figure& figure, const FigureLayout& layout, std::string& svg) {
  // Labels of vertical lines go in rows from the top of the plot: each takes the first row where
  // it clears the labels already there (close mode frequencies would otherwise print over each
  // other), and one that would run past the right edge is set to the left of its line.
  constexpr double kLabelFont = 11.5, kLabelRow = 13.5;
  std::vector<std::vector<std::pair<double, double>>> rows;  // per row: the [x0, x1] taken
  for (const ReferenceLine& line : figure.reference_lines) {
    const bool vertical = line.orientation == ReferenceLine::Orientation::Vertical;
    if (!usable(line.at, vertical ? figure.x.scale : figure.y.scale)) continue;
    svg += "<g class=\"reference-line\" data-label=\"" + xml_escape(line.label) + "\">";
    if (vertical) {
      const double px = layout.xmap.to_pixel(line.at);
      svg += "<line x1=\"" + svg_number(px) + "\" y1=\"" + svg_number(layout.plot_top) + "\" x2=\"" +
             svg_number(px) + "\" y2=\"" + svg_number(layout.plot_bottom) +
             "\" stroke=\"#555555\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>";
      const double w = text_width(line.label, kLabelFont);
      const bool left = px + 4 + w > layout.plot_right;
      const double x0 = left ? px - 4 - w : px + 4, x1 = x0 + w;
      std::size_t row = 0;
      const auto clear = [&](std::size_t r) {
        for (const auto& [a, b] : rows[r]) {
          if (x0 < b + 3 && a < x1 + 3) return false;
        }
        return true;
      };
      while (row < rows.size() && !clear(row)) ++row;
      if (row == rows.size()) rows.emplace_back();
      rows[row].emplace_back(x0, x1);
      svg += text_element(left ? px - 4 : px + 4, layout.plot_top + 14 + kLabelRow * static_cast<double>(row),
                          left ? "end" : "start", kLabelFont, xml_escape(line.label), "fill=\"#333333\"");
    } else {
      const double py = layout.ymap.to_pixel(line.at);
      svg += "<line x1=\"" + svg_number(layout.plot_left) + "\" y1=\"" + svg_number(py) + "\" x2=\"" +
             svg_number(layout.plot_right) + "\" y2=\"" + svg_number(py) +
             "\" stroke=\"#555555\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>";
      svg += text_element(layout.plot_right - 4, py - 5, "end", 11.5, xml_escape(line.label),
                          "fill=\"#333333\"");
    }
    svg += "</g>\n";
  }
}

// One series: runs of drawable points (a point off a log axis breaks the line) as polylines
// thinned to the pixel columns, and markers.
void draw_series(const Figure& figure, const FigureLayout& layout, std::size_t i, std::string& svg) {
  const Series& s = figure.series[i];
  const std::string color = series_color(figure, i);
  svg += "<g class=\"series\" data-label=\"" + xml_escape(s.label) + "\" data-points=\"" +
         std::to_string(s.x.size()) + "\">\n";
  std::vector<std::vector<PixelPoint>> runs(1);
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    if (!usable(s.x[k], figure.x.scale) || !usable(s.y[k], figure.y.scale)) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().push_back({layout.xmap.to_pixel(s.x[k]), layout.ymap.to_pixel(s.y[k])});
  }
  if (s.style != SeriesStyle::Markers) {
    const std::string stroke = " fill=\"none\" stroke=\"" + color +
                               "\" stroke-width=\"1.8\" stroke-linejoin=\"round\"" +
                               (s.dashed ? " stroke-dasharray=\"7 4\"" : "");
    for (const auto& run : runs) {
      if (run.size() < 2) continue;
      svg += "<polyline" + stroke + " points=\"";
      bool first = true;
      for (const PixelPoint& p : thin_to_columns(run)) {
        if (!first) svg += ' ';
        first = false;
        svg += svg_number(p.x) + "," + svg_number(p.y);
      }
      svg += "\"/>\n";
    }
  }
  if (s.style != SeriesStyle::Line) {
    for (const auto& run : runs) {
      for (const PixelPoint& p : run) svg += marker_svg(s.marker, p.x, p.y, color);
    }
    svg += "\n";
  }
  svg += "</g>\n";
}

void draw_legend_and_notes(const Figure& figure, const FigureLayout& layout, std::string& svg) {
  const double legend_top = layout.plot_bottom + 46.0;
  svg += "<g class=\"legend\" font-size=\"" + svg_number(kLegendFont) + "\" fill=\"#222222\">\n";
  for (const LegendEntry& entry : layout.legend) {
    const Series& s = figure.series[entry.series];
    const std::string color = series_color(figure, entry.series);
    const double x = layout.plot_left + entry.x, y = legend_top + entry.y * kLegendRow + 9.0;
    svg += "<g class=\"legend-entry\">";
    if (s.style != SeriesStyle::Markers) {
      svg += "<line x1=\"" + svg_number(x) + "\" y1=\"" + svg_number(y) + "\" x2=\"" + svg_number(x + 24) +
             "\" y2=\"" + svg_number(y) + "\" stroke=\"" + color + "\" stroke-width=\"2.2\"" +
             (s.dashed ? " stroke-dasharray=\"7 4\"" : "") + "/>";
    }
    if (s.style != SeriesStyle::Line) svg += marker_svg(s.marker, x + 12, y, color);
    svg += "<text x=\"" + svg_number(x + 30) + "\" y=\"" + svg_number(y + 4) + "\">" +
           xml_escape(s.label) + "</text></g>\n";
  }
  svg += "</g>\n";
  if (figure.notes.empty()) return;
  svg += "<g class=\"notes\" fill=\"#444444\">\n";
  const double notes_top = legend_top + layout.legend_rows * kLegendRow + 12.0;
  for (std::size_t k = 0; k < figure.notes.size(); ++k) {
    svg += text_element(layout.plot_left, notes_top + static_cast<double>(k) * kNoteRow, "start",
                        kNoteFont, xml_escape(figure.notes[k]));
  }
  svg += "</g>\n";
}

}  // namespace

std::string render_svg(const Figure& figure) {
  const FigureLayout layout = layout_figure(figure);
  std::string svg;
  svg.reserve(64 * 1024);
  draw_header(figure, layout, svg);
  draw_grid(figure, layout, svg);
  draw_axes(figure, layout, svg);
  // Reference lines, then the data, both clipped to the plot area.
  svg += "<g clip-path=\"url(#" + layout.clip_id + ")\">\n";
  draw_reference_lines(figure, layout, svg);
  for (std::size_t i = 0; i < figure.series.size(); ++i) draw_series(figure, layout, i, svg);
  svg += "</g>\n";
  svg += "<rect class=\"frame\" x=\"" + svg_number(layout.plot_left) + "\" y=\"" + svg_number(layout.plot_top) +
         "\" width=\"" + svg_number(layout.plot_right - layout.plot_left) + "\" height=\"" +
         svg_number(layout.plot_bottom - layout.plot_top) + "\" fill=\"none\" stroke=\"#333333\"/>\n";
  draw_legend_and_notes(figure, layout, svg);
  svg += "</svg>\n";
  return svg;
}

}  // namespace aeroresp::api::plots
