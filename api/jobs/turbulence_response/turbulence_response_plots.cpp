#include "api/jobs/turbulence_response/turbulence_response_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "api/outputs/plots/plot_labels.hpp"

namespace aeroresp::api::plots {
namespace {

using nlohmann::json;

constexpr std::string_view kKinds[] = {"h", "psd", "exceedance"};

std::vector<std::string> band_coordinates(const json& band) {
  std::vector<std::string> names;
  const json& rms = member(band, "rms");
  for (const auto& code : representation_order(rms)) {
    for (const auto& [name, v] : rms.at(code).items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

std::string title_of(std::string_view kind, const std::string& coordinate, double t) {
  const std::string who = coordinate_title(coordinate) + ", " + flight_time_tag(t).substr(0, flight_time_tag(t).size() - 1) + " s F.T.";
  if (kind == "h") return "Frequency response to lateral turbulence, " + who;
  if (kind == "psd") return "Response PSD in turbulence, " + who;
  return "Exceedance rate (Rice), " + who;
}

std::string significant(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

Series styled(Series s, const std::string& code, std::size_t index) {
  s.color = representation_color(code, index);
  s.dashed = representation_dashed(code);
  return s;
}

}  // namespace

std::vector<PlotInfo> turbulence_response_plots(const json& result) {
  std::vector<PlotInfo> out;
  for (const json& band : elements_of(member(result, "bands"))) {
    const double t = band.value("flight_time_s", 0.0);
    const bool spectra = band.contains("frequency_response");
    for (const auto& c : band_coordinates(band)) {
      for (const auto kind : kKinds) {
        if (kind != "exceedance" && !spectra) continue;
        out.push_back({std::string(kind) + "_" + c + "_" + flight_time_tag(t), title_of(kind, c, t),
                       kind == "exceedance" ? "exceedance" : "frequency_response"});
      }
    }
  }
  return out;
}

std::optional<Figure> turbulence_response_figure(const json& result, std::string_view name) {
  for (const json& band : elements_of(member(result, "bands"))) {
    const double t = band.value("flight_time_s", 0.0);
    for (const auto& c : band_coordinates(band)) {
      for (const auto kind : kKinds) {
        if (name != std::string(kind) + "_" + c + "_" + flight_time_tag(t)) continue;
        const std::string unit = member(result, "units").value(c, std::string());
        Figure fig;
        fig.title = title_of(kind, c, t);
        const json& spec = member(band, "spectrum");
        fig.subtitle = spec.value("form", std::string()) + " lateral spectrum, sigma " +
                       format_tick(spec.value("sigma_mps", 0.0), 0.01) + " m/s, L " +
                       format_tick(spec.value("scale_m", 0.0), 1.0) + " m, U " +
                       format_tick(band.value("velocity_mps", 0.0), 0.1) + " m/s";
        const json& rms = member(band, "rms");
        std::size_t index = 0;
        if (kind == "exceedance") {
          fig.x = Axis("level y", unit);
          fig.y = Axis("upward crossings of y per second", "1/s", Scale::Log10);
          const json& n0 = member(band, "zero_crossing_rate_hz");
          const json& levels = member(member(band, "exceedance"), "level");
          for (const auto& code : representation_order(rms)) {
            const double sigma = member(rms, code).value(c, NAN), rate = member(n0, code).value(c, NAN);
            if (!(sigma > 0.0) || !(rate > 0.0)) continue;
            std::vector<double> y, n;
            for (int k = 0; k <= 120; ++k) {
              const double level = 6.0 * sigma * k / 120.0;
              y.push_back(level);
              n.push_back(rate * std::exp(-level * level / (2.0 * sigma * sigma)));
            }
            fig.series.push_back(styled(Series(code, y, n), code, index++));
            const double level = member(levels, code).value(c, NAN);
            if (std::isfinite(level) && code == representation_order(rms).front()) {
              fig.reference_lines.push_back({ReferenceLine::Orientation::Vertical, level,
                                             "exceeded with p in T (" + code + ")"});
            }
          }
          const json& ex = member(band, "exceedance");
          fig.notes.push_back("N(y) = N0 exp(-y^2 / 2 sigma^2); p = " + format_tick(ex.value("probability", 0.0), 0.001) +
                              " in " + format_tick(ex.value("duration_s", 0.0), 0.1) + " s");
          return fig;
        }
        const auto f = numbers(member(band, "frequency_hz"));
        fig.x = Axis("frequency", "Hz", Scale::Log10);
        if (kind == "h") {
          fig.y = Axis("|H|", unit.empty() ? "per m/s" : unit + " per m/s", Scale::Log10);
          const json& h = member(band, "frequency_response");
          for (const auto& code : representation_order(h)) {
            fig.series.push_back(styled(Series(code, f, numbers(member(member(member(h, code), c), "magnitude"))), code, index++));
          }
        } else {
          fig.y = Axis("PSD", unit.empty() ? "1/Hz" : "(" + unit + ")^2/Hz", Scale::Log10);
          const json& psd = member(band, "psd");
          for (const auto& code : representation_order(psd)) {
            fig.series.push_back(styled(Series(code + " (rms " + significant(member(rms, code).value(c, NAN)) + ")", f,
                                               numbers(member(member(psd, code), c))),
                                        code, index++));
          }
        }
        for (const json& m : elements_of(member(band, "modes"))) {
          if (m.value("mode", std::string()).starts_with("bending")) {
            fig.reference_lines.push_back({ReferenceLine::Orientation::Vertical, m.value("frequency_hz", 0.0), m.value("mode", std::string())});
          }
        }
        return fig;
      }
    }
  }
  return std::nullopt;
}

}  // namespace aeroresp::api::plots
