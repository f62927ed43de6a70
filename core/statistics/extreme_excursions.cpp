#include "core/statistics/extreme_excursions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/parameter_error.hpp"

namespace aeroresp::statistics {

namespace {

using Type = ExtremePoint::Type;

std::string sample_name(std::size_t i) { return "sample " + std::to_string(i); }
std::string point_name(std::size_t i) { return "point " + std::to_string(i); }

std::vector<double> excursions_of(const std::vector<ExtremePoint>& points) {
  std::vector<double> e;
  e.reserve(points.size());
  for (std::size_t k = 0; k + 1 < points.size(); ++k) e.push_back(std::abs(points[k + 1].value - points[k].value));
  return e;
}

double median_of(std::vector<double> x) {
  const std::size_t mid = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid), x.end());
  const double upper = x[mid];
  if (x.size() % 2 == 1) return upper;
  const double lower = *std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

// A run of equal samples [first, last] of the record.
struct Run {
  std::size_t first, last;
  double value;
};

std::vector<Run> runs_of(const std::vector<double>& values) {
  std::vector<Run> runs;
  runs.reserve(values.size());  // a run per sample where no two neighbours are equal
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!runs.empty() && values[i] == runs.back().value) {
      runs.back().last = i;
    } else {
      runs.push_back({i, i, values[i]});
    }
  }
  return runs;
}

}  // namespace

void EnvelopeSelection::validate() const {
  const auto fraction_ok = [](double f) { return std::isfinite(f) && f >= 0.0 && f < 1.0; };
  require_parameter(fraction_ok(min_excursion_fraction), "/min_excursion_fraction",
                    "min_excursion_fraction must lie in [0, 1)");
  require_parameter(fraction_ok(min_range_fraction), "/min_range_fraction", "min_range_fraction must lie in [0, 1)");
  require_parameter(std::isfinite(min_separation_m) && min_separation_m >= 0.0, "/min_separation_m",
                    "min_separation_m must be finite and >= 0");
}

const char* type_name(Type type) { return type == Type::Max ? "MAX" : "MIN"; }

std::vector<ExtremePoint> local_extremes(const std::vector<double>& altitude_m, const std::vector<double>& values,
                                         bool include_record_ends) {
  if (altitude_m.size() != values.size()) {
    throw std::invalid_argument("altitude_m has " + std::to_string(altitude_m.size()) + " samples but values has " +
                                std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(altitude_m[i])) throw std::invalid_argument("altitude_m of " + sample_name(i) + " is not finite");
    if (!std::isfinite(values[i])) throw std::invalid_argument("value of " + sample_name(i) + " is not finite");
    if (i > 0 && !(altitude_m[i] > altitude_m[i - 1])) {
      throw std::invalid_argument("altitude_m must increase strictly; " + sample_name(i) + " does not");
    }
  }
  const std::vector<Run> runs = runs_of(values);
  std::vector<ExtremePoint> out;
  if (runs.size() < 2) return out;  // constant (or empty) record: no turning points
  const auto point_at = [&](const Run& r, Type type) {
    // A plateau's turning point is taken at its middle.
    return ExtremePoint{0.5 * (altitude_m[r.first] + altitude_m[r.last]), r.value, type};
  };
  if (include_record_ends) out.push_back(point_at(runs.front(), runs[0].value > runs[1].value ? Type::Max : Type::Min));
  for (std::size_t k = 1; k + 1 < runs.size(); ++k) {
    const double prev = runs[k - 1].value, here = runs[k].value, next = runs[k + 1].value;
    if (here > prev && here > next) out.push_back(point_at(runs[k], Type::Max));
    if (here < prev && here < next) out.push_back(point_at(runs[k], Type::Min));
  }
  if (include_record_ends) {
    const Run& last = runs.back();
    const Type type = last.value > runs[runs.size() - 2].value ? Type::Max : Type::Min;
    // With two runs only, the two ends are the only points and already alternate.
    out.push_back(point_at(last, type));
  }
  return out;
}

std::vector<ExtremePoint> filter_envelope_extremes(std::vector<ExtremePoint> points,
                                                   const EnvelopeSelection& selection) {
  selection.validate();
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!std::isfinite(points[k].value)) throw std::invalid_argument("value of " + point_name(k) + " is not finite");
    if (k > 0 && !(points[k].altitude_m > points[k - 1].altitude_m)) {
      throw std::invalid_argument("candidates must increase strictly in altitude; " + point_name(k) + " does not");
    }
    if (k > 0 && points[k].type == points[k - 1].type) {
      throw std::invalid_argument("candidates must alternate MAX/MIN; " + point_name(k) + " does not");
    }
  }
  if (points.size() < 4) return points;  // nothing can go without leaving fewer than 3

  const auto [lowest, highest] = std::minmax_element(points.begin(), points.end(),
      [](const ExtremePoint& a, const ExtremePoint& b) { return a.value < b.value; });
  const double range_gate = selection.min_range_fraction * (highest->value - lowest->value);

  // O(n^2) for n candidates: fine for band windows (a few hundred extremes; the job caps a
  // record at 20000 samples, ~0.1 s).
  while (points.size() >= 4) {
    const std::vector<double> e = excursions_of(points);
    const double gate = std::max(selection.min_excursion_fraction * median_of(e), range_gate);
    const std::size_t last = e.size() - 1;
    const bool interior_allowed = points.size() >= 5;  // removing an interior pair of four leaves two
    std::size_t best = SelectionIssue::npos;
    for (std::size_t k = 0; k <= last; ++k) {
      if (k != 0 && k != last && !interior_allowed) continue;
      // Only a local minimum of the excursions can go without losing a point of the envelope.
      const bool local_min = (k == 0 || e[k - 1] >= e[k]) && (k == last || e[k + 1] >= e[k]);
      const bool too_small = e[k] < gate;
      const bool too_close = points[k + 1].altitude_m - points[k].altitude_m < selection.min_separation_m;
      if (local_min && (too_small || too_close) && (best == SelectionIssue::npos || e[k] < e[best])) best = k;
    }
    if (best == SelectionIssue::npos) break;
    const auto at = [&](std::size_t i) { return points.begin() + static_cast<std::ptrdiff_t>(i); };
    if (best == 0) {
      points.erase(at(0));
    } else if (best == last) {
      points.erase(at(last + 1));
    } else {
      points.erase(at(best), at(best + 2));
    }
  }
  return points;
}

std::vector<ExtremePoint> select_envelope_extremes(const std::vector<double>& altitude_m,
                                                   const std::vector<double>& values,
                                                   const EnvelopeSelection& selection) {
  return filter_envelope_extremes(local_extremes(altitude_m, values, selection.include_record_ends), selection);
}

std::optional<SelectionIssue> find_selection_issue(const std::vector<ExtremePoint>& points) {
  if (points.size() < 3) {
    return SelectionIssue{SelectionIssue::npos, "", "needs at least 3 points (2 excursions for the line fit), got " +
                                                    std::to_string(points.size())};
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const ExtremePoint& p = points[k];
    if (!std::isfinite(p.altitude_m)) return SelectionIssue{k, "altitude_m", "altitude_m of " + point_name(k) + " is not finite"};
    if (!std::isfinite(p.value)) return SelectionIssue{k, "value", "value of " + point_name(k) + " is not finite"};
    if (k == 0) continue;
    const ExtremePoint& q = points[k - 1];
    if (!(p.altitude_m > q.altitude_m)) {
      return SelectionIssue{k, "altitude_m", "altitude_m must increase strictly; " + point_name(k) + " does not"};
    }
    if (p.type == q.type) {
      return SelectionIssue{k, "type", "extremes must alternate MAX/MIN; points " + std::to_string(k - 1) + " and " +
                                   std::to_string(k) + " are both " + type_name(p.type)};
    }
    const double max_value = p.type == Type::Max ? p.value : q.value;
    const double min_value = p.type == Type::Max ? q.value : p.value;
    if (max_value < min_value) {
      return SelectionIssue{k, "value", "a MAX lies below its neighbouring MIN at " + point_name(k)};
    }
  }
  return std::nullopt;
}

std::vector<double> gumbel_reduced_variates(std::size_t n) {
  std::vector<double> y;
  y.reserve(n);
  for (std::size_t m = 1; m <= n; ++m) {
    const double phi = static_cast<double>(m) / static_cast<double>(n + 1);
    y.push_back(-std::log(-std::log(phi)));
  }
  return y;
}

double local_average(const std::vector<ExtremePoint>& points) {
  if (points.empty()) throw std::invalid_argument("local_average of no points");
  const std::size_t n = points.size();
  // An odd count has one extra MAX (or MIN); halving the ends balances them.
  const bool halve_ends = n % 2 == 1 && n > 1;
  double sum = 0.0, weights = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = halve_ends && (k == 0 || k == n - 1) ? 0.5 : 1.0;
    sum += w * points[k].value;
    weights += w;
  }
  return sum / weights;
}

ExcursionStatistics analyze_extremes(std::vector<ExtremePoint> points) {
  if (const auto issue = find_selection_issue(points)) throw std::invalid_argument(issue->what);
  ExcursionStatistics s;
  s.excursions = excursions_of(points);
  std::sort(s.excursions.begin(), s.excursions.end());
  s.count = s.excursions.size();
  const std::vector<double> y = gumbel_reduced_variates(s.count);

  // Least squares of x on y (CR-326 fits the observed variate against the reduced one).
  const double n = static_cast<double>(s.count);
  double y_mean = 0.0, x_mean = 0.0;
  for (std::size_t m = 0; m < s.count; ++m) {
    y_mean += y[m];
    x_mean += s.excursions[m];
  }
  y_mean /= n;
  x_mean /= n;
  double syy = 0.0, sxy = 0.0;
  for (std::size_t m = 0; m < s.count; ++m) {
    syy += (y[m] - y_mean) * (y[m] - y_mean);
    sxy += (y[m] - y_mean) * (s.excursions[m] - x_mean);
  }
  s.gumbel_b = sxy / syy;  // syy > 0: the y_m are distinct for n >= 2
  s.gumbel_a = x_mean - s.gumbel_b * y_mean;

  s.local_average = local_average(points);
  s.expected_max_excursion = s.gumbel_a + s.gumbel_b * y.back();
  s.expected_max = s.local_average + 0.5 * s.expected_max_excursion;
  s.observed_max = std::max_element(points.begin(), points.end(), [](const ExtremePoint& a, const ExtremePoint& b) {
                     return a.value < b.value;
                   })->value;
  s.points = std::move(points);
  return s;
}

}  // namespace aeroresp::statistics
