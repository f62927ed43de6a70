#include "core/statistics/paired_extremes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>
#include <stdexcept>

#include "core/number_text.hpp"
#include "core/parameter_error.hpp"

namespace aeroresp::statistics {

namespace {

using Type = ExtremePoint::Type;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string metres(double x) { return number_text(x) + " m"; }

// Where `p` sits in the record: the sample nearest its altitude (a plateau's point is at the
// middle of its run, whose value it has).
std::size_t index_of(const std::vector<double>& altitude_m, double h) {
  const auto it = std::lower_bound(altitude_m.begin(), altitude_m.end(), h);
  if (it == altitude_m.end()) return altitude_m.size() - 1;
  const auto i = static_cast<std::size_t>(it - altitude_m.begin());
  return i > 0 && h - altitude_m[i - 1] < altitude_m[i] - h ? i - 1 : i;
}

// The turning point q of `candidates` (local_extremes of the other record `values`) that
// matches reference point p: of p's type, within [lo, hi], such that on the samples between p
// and q the reference stays at or inside p's value and the other record at or inside q's (so p
// is the reference's extreme and q the other's over the span holding both: this is what bounds
// |r_rep(q) - r_ref(p)| by max |r_rep - r_ref|); the nearest such q, nullopt when none.
std::optional<ExtremePoint> match_in(const std::vector<double>& altitude_m, const std::vector<double>& ref,
                                     const std::vector<double>& values, const std::vector<ExtremePoint>& candidates,
                                     const ExtremePoint& p, double lo, double hi) {
  const double sign = p.type == Type::Max ? 1.0 : -1.0;
  const std::size_t ip = index_of(altitude_m, p.altitude_m);
  std::optional<ExtremePoint> best;
  for (auto it = std::lower_bound(candidates.begin(), candidates.end(), lo,
                                  [](const ExtremePoint& c, double h) { return c.altitude_m < h; });
       it != candidates.end() && it->altitude_m <= hi; ++it) {
    if (it->type != p.type) continue;
    if (best && std::abs(it->altitude_m - p.altitude_m) >= std::abs(best->altitude_m - p.altitude_m)) continue;
    const std::size_t iq = index_of(altitude_m, it->altitude_m);
    bool ok = true;
    for (std::size_t i = std::min(ip, iq); ok && i <= std::max(ip, iq); ++i) {
      ok = sign * ref[i] <= sign * p.value && sign * values[i] <= sign * it->value;
    }
    if (ok) best = *it;
  }
  return best;
}

}  // namespace

void PairingOptions::validate() const {
  selection.validate();
  require_parameter(std::isfinite(match_tolerance_m) && match_tolerance_m >= 0.0, "/match_tolerance_m",
                    "match_tolerance_m must be finite and >= 0");
}

namespace {

// max |a_i - b_i| over equally long records, and whether every a_i is finite (a leaf, so the
// running maximum stays in a register).
std::pair<double, bool> max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  bool finite = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    finite = finite && std::isfinite(a[i]);
    d = std::max(d, std::abs(a[i] - b[i]));
  }
  return {d, finite};
}

// Row k of a paired selection: the reference's point and each representation's match (or why
// there is none).
struct PairedRow {
  std::map<std::string, ExtremePoint> points;
  std::string unmatched;  // the reason, empty when every representation matched
};

void check_series(const std::vector<double>& altitude_m, const std::map<std::string, std::vector<double>>& series,
                  const std::string& reference, const PairingOptions& settings) {
  settings.validate();
  if (series.find(reference) == series.end()) {
    throw std::invalid_argument("reference representation '" + reference + "' is absent");
  }
  for (const auto& [rep, values] : series) {
    if (values.size() != altitude_m.size()) {
      throw std::invalid_argument("representation '" + rep + "' has " + std::to_string(values.size()) +
                                  " samples but altitude_m has " + std::to_string(altitude_m.size()));
    }
  }
}

// Each representation's turning point of the reference point's type at the matching altitude.
std::vector<PairedRow> match_rows(const std::vector<double>& altitude_m,
                                  const std::map<std::string, std::vector<double>>& series,
                                  const std::string& reference, const PairingOptions& settings,
                                  const std::vector<ExtremePoint>& envelope) {
  const std::vector<double>& reference_values = series.at(reference);
  std::vector<PairedRow> rows(envelope.size());
  std::map<std::string, std::vector<ExtremePoint>> rep_candidates;
  for (const auto& [rep, values] : series) {
    if (rep != reference) rep_candidates[rep] = local_extremes(altitude_m, values, settings.selection.include_record_ends);
  }
  const double tol = settings.match_tolerance_m;
  for (std::size_t k = 0; k < envelope.size(); ++k) {
    const ExtremePoint& p = envelope[k];
    // Within the tolerance and short of the neighbouring points of the same type (so no two
    // points of a type can claim the same swing); match_window narrows this to the samples
    // over which p is the reference's extreme.
    const double lo = std::max(p.altitude_m - tol, k > 1 ? envelope[k - 2].altitude_m + 1e-9
                                                           : -std::numeric_limits<double>::infinity());
    const double hi = std::min(p.altitude_m + tol, k + 2 < envelope.size() ? envelope[k + 2].altitude_m - 1e-9
                                                                           : std::numeric_limits<double>::infinity());
    for (const auto& [rep, values] : series) {
      if (rep == reference) {
        rows[k].points[rep] = p;
        continue;
      }
      const auto match = match_in(altitude_m, reference_values, values, rep_candidates.at(rep), p, lo, hi);
      if (!match) {
        if (rows[k].unmatched.empty()) {
          rows[k].unmatched = std::string("no ") + type_name(p.type) + " of " + rep + " within " + metres(lo) +
                              " ... " + metres(hi) + " that is its extreme over the span to the reference's " +
                              "(match tolerance " + metres(tol) + ")";
        }
        continue;
      }
      rows[k].points[rep] = *match;
    }
  }
  return rows;
}

// Matches must keep the reference's order (windows of neighbours of opposite type overlap).
void require_ascending_matches(std::vector<PairedRow>& rows) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    for (const auto& [rep, q] : rows[k].points) {
      const auto prev = rows[k - 1].points.find(rep);
      if (prev != rows[k - 1].points.end() && !(q.altitude_m > prev->second.altitude_m) && rows[k].unmatched.empty()) {
        rows[k].unmatched = "the match of " + rep + " does not lie above its match of the point before";
      }
    }
  }
}

// Drops the unmatched points, each with the neighbour of smaller excursion, from all
// representations alike (alternation is kept; the reference decides which neighbour).
void drop_unmatched(std::vector<PairedRow>& rows, const std::string& reference, std::vector<PairedSelection::Dropped>& dropped) {
  for (;;) {
    const auto it = std::find_if(rows.begin(), rows.end(), [](const PairedRow& r) { return !r.unmatched.empty(); });
    if (it == rows.end()) break;
    const auto k = static_cast<std::size_t>(it - rows.begin());
    const auto drop = [&](std::size_t j, const std::string& reason) {
      dropped.push_back({rows[j].points.at(reference), reason});
    };
    drop(k, rows[k].unmatched);
    if (k == 0 || k + 1 == rows.size()) {
      rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(k));
      continue;
    }
    const double v = rows[k].points.at(reference).value;
    const double below = std::abs(v - rows[k - 1].points.at(reference).value);
    const double above = std::abs(v - rows[k + 1].points.at(reference).value);
    // Dropping (k-1, k) puts k-2 next to k+1, dropping (k, k+1) puts k-1 next to k+2: an option
    // that would leave a MAX below its neighbouring MIN in some representation is avoided.
    const auto keeps_envelope = [&](std::size_t a, std::size_t b) {
      if (b >= rows.size()) return true;  // at a record end nothing becomes adjacent
      for (const auto& [rep, pa] : rows[a].points) {
        const auto found = rows[b].points.find(rep);
        if (found == rows[b].points.end()) continue;  // unmatched there: that row goes too
        const ExtremePoint& pb = found->second;
        const double max_value = pa.type == Type::Max ? pa.value : pb.value;
        const double min_value = pa.type == Type::Max ? pb.value : pa.value;
        if (max_value < min_value) return false;
      }
      return true;
    };
    const bool drop_below_ok = k < 2 || keeps_envelope(k - 2, k + 1);
    const bool drop_above_ok = keeps_envelope(k - 1, k + 2);
    // An unmatched neighbour goes first; otherwise the option that keeps the envelope, then the
    // smaller swing.
    const bool prev_unmatched = !rows[k - 1].unmatched.empty(), next_unmatched = !rows[k + 1].unmatched.empty();
    std::size_t j;
    if (next_unmatched != prev_unmatched) {
      j = next_unmatched ? k + 1 : k - 1;
    } else if (drop_below_ok != drop_above_ok) {
      j = drop_below_ok ? k - 1 : k + 1;
    } else {
      j = below <= above ? k - 1 : k + 1;
    }
    if (rows[j].unmatched.empty()) {
      drop(j, "neighbour of an unmatched point (kept MAX/MIN alternating)");
    } else {
      drop(j, rows[j].unmatched);
    }
    const std::size_t from = std::min(j, k);
    rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(from), rows.begin() + static_cast<std::ptrdiff_t>(from + 2));
  }
}

}  // namespace

PairedSelection select_paired_extremes(const std::vector<double>& altitude_m,
                                       const std::map<std::string, std::vector<double>>& series,
                                       const std::string& reference, const PairingOptions& settings) {
  check_series(altitude_m, series, reference, settings);
  const std::vector<double>& reference_values = series.at(reference);
  PairedSelection out;
  out.reference = reference;
  const auto candidates = local_extremes(altitude_m, reference_values, settings.selection.include_record_ends);
  out.reference_candidates = candidates.size();
  const std::vector<ExtremePoint> envelope = filter_envelope_extremes(candidates, settings.selection);
  for (const auto& [rep, values] : series) {
    // local_extremes has checked altitudes and the reference's values; the others here.
    const auto [d, finite] = max_abs_difference(values, reference_values);
    if (!finite) {
      const auto bad = std::find_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); });
      throw std::invalid_argument("value of sample " + std::to_string(bad - values.begin()) + " of '" + rep +
                                  "' is not finite");
    }
    out.max_difference[rep] = d;
  }
  std::vector<PairedRow> rows = match_rows(altitude_m, series, reference, settings, envelope);
  require_ascending_matches(rows);
  drop_unmatched(rows, reference, out.dropped);
  for (const auto& [rep, values] : series) {
    std::vector<ExtremePoint>& points = out.points[rep];
    points.reserve(rows.size());
    for (const PairedRow& r : rows) points.push_back(r.points.at(rep));
  }
  return out;
}

ExtremeSummary summarize_extremes(const std::vector<ExtremePoint>& points, std::size_t min_fit_excursions) {
  ExtremeSummary s{points, {}, 0, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, ""};
  if (points.empty()) {
    s.reason = "no envelope extremes in the window (the response has no turning point there)";
    return s;
  }
  s.local_average = local_average(points);
  s.observed_abs_max = 0.0;
  for (const ExtremePoint& p : points) s.observed_abs_max = std::max(s.observed_abs_max, std::abs(p.value));
  s.observed_max = std::max_element(points.begin(), points.end(), [](const ExtremePoint& a, const ExtremePoint& b) {
                     return a.value < b.value;
                   })->value;
  if (points.size() < 2) {
    s.reason = "1 envelope extreme in the window: no excursion, so no line fit and no expected maximum";
    return s;
  }
  for (std::size_t k = 0; k + 1 < points.size(); ++k) s.excursions.push_back(std::abs(points[k + 1].value - points[k].value));
  std::sort(s.excursions.begin(), s.excursions.end());
  s.count = s.excursions.size();
  s.mean_excursion = std::accumulate(s.excursions.begin(), s.excursions.end(), 0.0) / static_cast<double>(s.count);
  const std::size_t need = std::max<std::size_t>(min_fit_excursions, 2);
  if (s.count < need) {
    s.reason = std::to_string(s.count) + " excursion" + (s.count == 1 ? "" : "s") +
               " in the window: the Gumbel line needs at least " + std::to_string(need) +
               " for a least-squares fit, so no expected maximum";
    return s;
  }
  if (const auto issue = find_selection_issue(points)) {
    s.reason = "the selection cannot be fitted: " + issue->what;
    return s;
  }
  const ExcursionStatistics full = analyze_extremes(points);
  s.gumbel_a = full.gumbel_a;
  s.gumbel_b = full.gumbel_b;
  s.expected_max_excursion = full.expected_max_excursion;
  s.expected_max = full.expected_max;
  return s;
}

double guarded_ratio(double value, double reference, double reference_mean_excursion, double min_fraction,
                     const std::string& what, std::string& reason) {
  reason.clear();
  if (!std::isfinite(value) || !std::isfinite(reference)) {
    reason = "no " + what + " (see the extremes' reason)";
    return kNaN;
  }
  const double swing = std::isfinite(reference_mean_excursion) ? reference_mean_excursion : 0.0;
  if (reference == 0.0 || std::abs(reference) < min_fraction * swing) {
    reason = "the reference's " + what + " (" + number_text(reference) + ") is too near zero to divide by: below " +
             number_text(min_fraction) + " x its mean excursion (" + number_text(swing) + ")";
    return kNaN;
  }
  const double r = value / reference;
  if (!std::isfinite(r) || !(r > 0.0)) {
    reason = "the " + what + " and the reference's (" + number_text(value) + ", " + number_text(reference) +
             ") differ in sign: no ratio";
    return kNaN;
  }
  return r;
}

BandAnalysis analyze_band(const std::vector<double>& altitude_m,
                          const std::map<std::string, std::map<std::string, std::vector<double>>>& responses,
                          const std::vector<std::string>& representations,
                          const std::vector<std::string>& coordinates, const std::string& reference,
                          double flight_time_s, const PairingOptions& settings) {
  BandAnalysis out;
  for (const std::string& coordinate : coordinates) {
    std::map<std::string, std::vector<double>> series;
    for (const std::string& rep : representations) {
      const auto r = responses.find(rep);
      if (r == responses.end()) throw std::invalid_argument("representation '" + rep + "' has no responses");
      const auto c = r->second.find(coordinate);
      if (c == r->second.end()) {
        throw std::invalid_argument("representation '" + rep + "' has no response of coordinate '" + coordinate + "'");
      }
      series.emplace(rep, c->second);
    }
    CoordinateAnalysis analysis;
    analysis.selection = select_paired_extremes(altitude_m, series, reference, settings);
    for (const std::string& rep : representations) {
      ExtremeSummary summary = summarize_extremes(analysis.selection.points.at(rep), settings.min_fit_excursions);
      double abs_max = 0.0;
      for (const double v : series.at(rep)) abs_max = std::max(abs_max, std::abs(v));
      summary.observed_abs_max = series.at(rep).empty() ? summary.observed_abs_max : abs_max;
      analysis.summaries.emplace(rep, std::move(summary));
    }
    const ExtremeSummary& base = analysis.summaries.at(reference);
    for (const std::string& rep : representations) {
      const ExtremeSummary& summary = analysis.summaries.at(rep);
      PairedRatioRow row;
      row.flight_time_s = flight_time_s;
      row.coordinate = coordinate;
      row.representation = rep;
      row.is_reference = rep == reference;
      row.matched_points = summary.points.size();
      const double f = settings.min_reference_swing_fraction;
      row.average_ratio = guarded_ratio(summary.local_average, base.local_average, base.mean_excursion, f, "local average",
                                        row.average_reason);
      row.observed_max_ratio = guarded_ratio(summary.observed_max, base.observed_max, base.mean_excursion, f,
                                             "observed maximum", row.observed_max_reason);
      row.expected_max_ratio = guarded_ratio(summary.expected_max, base.expected_max, base.mean_excursion, f,
                                             "expected maximum", row.expected_max_reason);
      // Say why a statistic is missing rather than only that it is.
      const auto missing = [&](double mine, double theirs, std::string& reason) {
        if (std::isnan(mine) && !summary.reason.empty()) {
          reason = summary.reason;
        } else if (std::isnan(theirs) && !base.reason.empty()) {
          reason = "reference: " + base.reason;
        }
      };
      missing(summary.local_average, base.local_average, row.average_reason);
      missing(summary.observed_max, base.observed_max, row.observed_max_reason);
      missing(summary.expected_max, base.expected_max, row.expected_max_reason);
      out.rows.push_back(std::move(row));
    }
    out.coordinates.emplace(coordinate, std::move(analysis));
  }
  return out;
}

BandAnalysis withheld_band_analysis(const std::vector<std::string>& representations,
                                    const std::vector<std::string>& coordinates, const std::string& reference,
                                    double flight_time_s, const std::string& reason) {
  BandAnalysis out;
  for (const std::string& coordinate : coordinates) {
    CoordinateAnalysis analysis;
    analysis.selection.reference = reference;
    for (const std::string& rep : representations) {
      analysis.selection.points[rep] = {};
      ExtremeSummary summary{{}, {}, 0, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, reason};
      analysis.summaries.emplace(rep, std::move(summary));
      PairedRatioRow row;
      row.flight_time_s = flight_time_s;
      row.coordinate = coordinate;
      row.representation = rep;
      row.is_reference = rep == reference;
      row.average_ratio = row.observed_max_ratio = row.expected_max_ratio = kNaN;
      row.average_reason = row.observed_max_reason = row.expected_max_reason = reason;
      out.rows.push_back(std::move(row));
    }
    out.coordinates.emplace(coordinate, std::move(analysis));
  }
  return out;
}

}  // namespace aeroresp::statistics
