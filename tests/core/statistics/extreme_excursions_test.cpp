#include "core/statistics/extreme_excursions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/parameter_error.hpp"
#include "core/statistics/paired_extremes.hpp"

namespace aeroresp::statistics {
namespace {

using Type = ExtremePoint::Type;

struct SampledRecord {
  std::vector<double> altitude_m, values;
};

// f(h) sampled every `step_m` on [from_m, to_m].
template <class F>
SampledRecord sampled(double from_m, double to_m, double step_m, F f) {
  SampledRecord r;
  for (long k = 0;; ++k) {
    const double h = from_m + static_cast<double>(k) * step_m;
    if (h > to_m + 1e-9) break;
    r.altitude_m.push_back(h);
    r.values.push_back(f(h));
  }
  return r;
}

std::vector<ExtremePoint> alternating(const std::vector<double>& values, Type first) {
  std::vector<ExtremePoint> points;
  Type type = first;
  for (std::size_t k = 0; k < values.size(); ++k) {
    points.push_back({100.0 * static_cast<double>(k), values[k], type});
    type = type == Type::Max ? Type::Min : Type::Max;
  }
  return points;
}

bool alternates(const std::vector<ExtremePoint>& points) {
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (points[k].type == points[k - 1].type) return false;
  }
  return true;
}

// ---- (f) reduced variates ---------------------------------------------------------------------

TEST(GumbelReducedVariates, ThreeOrderedExcursions) {
  // y_m = -ln(-ln(m / 4)) for m = 1, 2, 3, by hand: -ln(ln 4), -ln(ln 2), -ln(ln(4/3)).
  const std::vector<double> y = gumbel_reduced_variates(3);
  ASSERT_EQ(y.size(), 3u);
  EXPECT_NEAR(y[0], -0.32663425997828094, 1e-14);
  EXPECT_NEAR(y[1], 0.36651292058166435, 1e-14);
  EXPECT_NEAR(y[2], 1.2458993237072382, 1e-14);
  EXPECT_NEAR(y[1], -std::log(std::log(2.0)), 1e-15);  // the median has Phi = 1/2
}

// ---- (a) a pure sinusoid ------------------------------------------------------------------------

TEST(AnalyzeExtremes, PureSinusoidHasEqualExcursionsAndNoSlope) {
  const double mean = 0.015, amplitude = 0.003, wavelength_m = 1000.0;
  // Peaks at 250 + 1000 k and troughs at 750 + 1000 k fall on samples.
  const SampledRecord r = sampled(0.0, 5000.0, 1.0, [&](double h) { return mean + amplitude * std::sin(2 * std::numbers::pi * h / wavelength_m); });
  const auto points = select_envelope_extremes(r.altitude_m, r.values, {});
  ASSERT_EQ(points.size(), 10u);  // 5 peaks, 5 troughs
  EXPECT_EQ(points.front().type, Type::Max);
  EXPECT_DOUBLE_EQ(points.front().altitude_m, 250.0);
  EXPECT_DOUBLE_EQ(points.back().altitude_m, 4750.0);

  const ExcursionStatistics s = analyze_extremes(points);
  EXPECT_EQ(s.count, 9u);
  for (const double x : s.excursions) EXPECT_NEAR(x, 2 * amplitude, 1e-15);
  EXPECT_NEAR(s.gumbel_b, 0.0, 1e-15);
  EXPECT_NEAR(s.gumbel_a, 2 * amplitude, 1e-15);
  EXPECT_NEAR(s.expected_max_excursion, 2 * amplitude, 1e-15);
  EXPECT_NEAR(s.local_average, mean, 1e-15);
  EXPECT_NEAR(s.expected_max, mean + amplitude, 1e-15);
  EXPECT_NEAR(s.observed_max, mean + amplitude, 1e-15);
}

TEST(AnalyzeExtremes, OddCountOfSinusoidExtremesStillAveragesToTheMean) {
  // MAX MIN MAX ... MAX: one MAX too many; the half weights remove the bias exactly.
  const auto points = alternating({2.0, 0.0, 2.0, 0.0, 2.0, 0.0, 2.0}, Type::Max);
  EXPECT_DOUBLE_EQ(analyze_extremes(points).local_average, 1.0);
}

// ---- (b) half weights ---------------------------------------------------------------------------

TEST(LocalAverage, OddCountHalvesFirstAndLast) {
  // MIN 1, MAX 5, MIN 2, MAX 6, MIN 3: (1/2 * 1 + 5 + 2 + 6 + 1/2 * 3) / (1/2 + 1 + 1 + 1 + 1/2)
  const auto points = alternating({1.0, 5.0, 2.0, 6.0, 3.0}, Type::Min);
  EXPECT_DOUBLE_EQ(local_average(points), 15.0 / 4.0);
  EXPECT_DOUBLE_EQ(analyze_extremes(points).local_average, 3.75);
}

TEST(LocalAverage, EvenCountIsThePlainMean) {
  const auto points = alternating({1.0, 5.0, 2.0, 6.0}, Type::Min);
  EXPECT_DOUBLE_EQ(local_average(points), 14.0 / 4.0);
}

// ---- (e) least squares against a hand computation -----------------------------------------------

TEST(AnalyzeExtremes, LeastSquaresLineOfFourExcursions) {
  // MIN 0, MAX 1, MIN -1, MAX 2, MIN 0: excursions 1, 2, 3, 2 -> ordered 1, 2, 2, 3.
  const ExcursionStatistics s = analyze_extremes(alternating({0.0, 1.0, -1.0, 2.0, 0.0}, Type::Min));
  ASSERT_EQ(s.excursions, (std::vector<double>{1.0, 2.0, 2.0, 3.0}));
  EXPECT_EQ(s.count, 4u);
  // By hand: y_m = -ln(-ln(m/5)); b = S_xy / S_yy, a = x_mean - b y_mean.
  const double y[4] = {-0.47588499532711054, 0.08742157179075517, 0.6717269920921219, 1.4999399867595158};
  const double x[4] = {1.0, 2.0, 2.0, 3.0};
  const double y_mean = (y[0] + y[1] + y[2] + y[3]) / 4.0, x_mean = 2.0;
  double sxy = 0.0, syy = 0.0;
  for (int m = 0; m < 4; ++m) {
    sxy += (y[m] - y_mean) * (x[m] - x_mean);
    syy += (y[m] - y_mean) * (y[m] - y_mean);
  }
  const double b = sxy / syy, a = x_mean - b * y_mean;
  EXPECT_NEAR(b, 0.9231996804368817, 1e-12);  // the same sums done in double elsewhere
  EXPECT_NEAR(s.gumbel_b, b, 1e-13);
  EXPECT_NEAR(s.gumbel_a, a, 1e-13);
  EXPECT_NEAR(s.gumbel_a, 1.588436761894755, 1e-12);
  EXPECT_NEAR(s.expected_max_excursion, a + b * y[3], 1e-13);  // the line at y_n
  EXPECT_NEAR(s.local_average, (0.5 * 0.0 + 1.0 - 1.0 + 2.0 + 0.5 * 0.0) / 4.0, 1e-15);
  EXPECT_NEAR(s.expected_max, 0.5 + 0.5 * (a + b * y[3]), 1e-13);
  EXPECT_DOUBLE_EQ(s.observed_max, 2.0);
}

// ---- (c) invariance to an offset ----------------------------------------------------------------

TEST(AnalyzeExtremes, OffsetMovesOnlyTheLevels) {
  const std::vector<double> v = {0.3, 1.7, 0.2, 2.4, -0.6, 1.1, 0.4, 1.9};
  const double c = 12.5;
  std::vector<double> shifted;
  for (const double x : v) shifted.push_back(x + c);
  const ExcursionStatistics s = analyze_extremes(alternating(v, Type::Min));
  const ExcursionStatistics t = analyze_extremes(alternating(shifted, Type::Min));
  ASSERT_EQ(s.excursions.size(), t.excursions.size());
  for (std::size_t k = 0; k < s.excursions.size(); ++k) EXPECT_NEAR(t.excursions[k], s.excursions[k], 1e-13);
  EXPECT_NEAR(t.gumbel_a, s.gumbel_a, 1e-12);
  EXPECT_NEAR(t.gumbel_b, s.gumbel_b, 1e-12);
  EXPECT_NEAR(t.expected_max_excursion, s.expected_max_excursion, 1e-12);
  EXPECT_NEAR(t.local_average, s.local_average + c, 1e-12);
  EXPECT_NEAR(t.expected_max, s.expected_max + c, 1e-12);
  EXPECT_NEAR(t.observed_max, s.observed_max + c, 1e-12);

  // The automatic selection does not care either.
  const SampledRecord r = sampled(0.0, 3000.0, 5.0, [](double h) { return std::sin(h / 90.0) + 0.3 * std::sin(h / 23.0); });
  SampledRecord r_shifted = r;
  for (double& x : r_shifted.values) x += c;
  const auto a = select_envelope_extremes(r.altitude_m, r.values, {});
  const auto b = select_envelope_extremes(r_shifted.altitude_m, r_shifted.values, {});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].altitude_m, b[k].altitude_m);
}

// ---- (d) automatic selection drops wiggles ------------------------------------------------------

// A unit sinusoid of 1000 m from trough (-250 m) to trough (4750 m): 5 peaks and 6 troughs.
void expect_big_swings_only(const std::vector<ExtremePoint>& points) {
  ASSERT_EQ(points.size(), 11u);
  EXPECT_TRUE(alternates(points));
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double nominal = -250.0 + 500.0 * static_cast<double>(k);
    EXPECT_NEAR(points[k].altitude_m, nominal, 35.0) << k;  // where the wiggle moves the turning point
    EXPECT_GT(std::abs(points[k].value), 0.95) << k;
    EXPECT_EQ(points[k].type, k % 2 == 0 ? Type::Min : Type::Max) << k;
  }
}

TEST(SelectEnvelopeExtremes, DropsWigglesNearThePeaks) {
  // A 50 m wiggle of 1 % adds a pair of extra turning points beside each peak and trough,
  // like the MAX/MIN pairs CR-326 left unchecked (e.g. 11713/11763 m in Fig. 27).
  const SampledRecord r = sampled(-250.0, 4750.0, 1.0, [](double h) {
    return std::sin(2 * std::numbers::pi * h / 1000.0) + 0.01 * std::sin(2 * std::numbers::pi * h / 50.0);
  });
  const auto candidates = local_extremes(r.altitude_m, r.values);
  EXPECT_EQ(candidates.size(), 30u);
  expect_big_swings_only(select_envelope_extremes(r.altitude_m, r.values, {}));
  EnvelopeSelection median_only;
  median_only.min_range_fraction = 0.0;  // here the median alone suffices
  expect_big_swings_only(select_envelope_extremes(r.altitude_m, r.values, median_only));
}

TEST(SelectEnvelopeExtremes, DropsWigglesEverywhere) {
  // A 20 m wiggle of 3 % turns every flank into a staircase: 500 turning points, whose median
  // excursion is itself a wiggle; the range gate (5 % of the record's range) removes them.
  const SampledRecord r = sampled(-250.0, 4750.0, 1.0, [](double h) {
    return std::sin(2 * std::numbers::pi * h / 1000.0) + 0.03 * std::sin(2 * std::numbers::pi * h / 20.0);
  });
  EXPECT_EQ(local_extremes(r.altitude_m, r.values).size(), 500u);
  expect_big_swings_only(select_envelope_extremes(r.altitude_m, r.values, {}));
  EnvelopeSelection median_only;
  median_only.min_range_fraction = 0.0;
  EXPECT_GT(select_envelope_extremes(r.altitude_m, r.values, median_only).size(), 100u);
}

TEST(SelectEnvelopeExtremes, MinimumSeparationMergesClosePairsOnly) {
  // MIN 0 @0, MAX 10 @100, MIN 9 @110, MAX 10.5 @120, MIN 0 @300, MAX 10 @400: the pair at
  // 110/120 m is a sizeable excursion (1.5 of 10.5) but only 10 m apart.
  const std::vector<ExtremePoint> c = {{0, 0.0, Type::Min},    {100, 10.0, Type::Max}, {110, 9.0, Type::Min},
                                       {120, 10.5, Type::Max}, {300, 0.0, Type::Min},  {400, 10.0, Type::Max}};
  EnvelopeSelection keep;
  keep.min_range_fraction = 0.0;
  keep.min_excursion_fraction = 0.1;
  EXPECT_EQ(filter_envelope_extremes(c, keep).size(), 6u);
  EnvelopeSelection merge = keep;
  merge.min_separation_m = 15.0;
  const auto out = filter_envelope_extremes(c, merge);
  ASSERT_EQ(out.size(), 4u);
  // The smaller excursion (100/110 m, 1.0) goes; the higher MAX (10.5 at 120 m) stays.
  EXPECT_EQ(out[1].altitude_m, 120.0);
  EXPECT_EQ(out[1].value, 10.5);
}

TEST(LocalExtremes, PlateausCountOnceAtTheirMiddle) {
  const std::vector<double> h = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> v = {0, 1, 2, 2, 2, 1, 1, 3, 0};
  // 2-2-2 is a MAX at h = 3; 1-1 after a fall and before a rise is a MIN at 5.5; 3 a MAX.
  const auto e = local_extremes(h, v);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].altitude_m, 3.0);
  EXPECT_EQ(e[0].type, Type::Max);
  EXPECT_EQ(e[1].altitude_m, 5.5);
  EXPECT_EQ(e[1].type, Type::Min);
  EXPECT_EQ(e[2].altitude_m, 7.0);
  // A step (rise, flat, rise) is no turning point.
  EXPECT_TRUE(local_extremes({0, 1, 2, 3}, {0, 1, 1, 2}).empty());
  EXPECT_TRUE(local_extremes({0, 1, 2}, {4, 4, 4}).empty());
  // Record ends, when asked for.
  const auto ends = local_extremes(h, v, true);
  ASSERT_EQ(ends.size(), 5u);
  EXPECT_EQ(ends.front().type, Type::Min);
  EXPECT_EQ(ends.back().type, Type::Min);
  EXPECT_TRUE(alternates(ends));
}

// ---- input checks ------------------------------------------------------------------------------

TEST(AnalyzeExtremes, RejectsTooFewOrBadPoints) {
  EXPECT_THROW(analyze_extremes(alternating({1.0, 2.0}, Type::Min)), std::invalid_argument);
  EXPECT_THROW(analyze_extremes(alternating({1.0, NAN, 2.0}, Type::Min)), std::invalid_argument);
  EXPECT_THROW(analyze_extremes(alternating({1.0, INFINITY, 2.0}, Type::Min)), std::invalid_argument);
  auto same_type = alternating({1.0, 2.0, 0.5}, Type::Min);
  same_type[1].type = Type::Min;
  EXPECT_THROW(analyze_extremes(same_type), std::invalid_argument);
  auto backwards = alternating({1.0, 2.0, 0.5}, Type::Min);
  backwards[2].altitude_m = backwards[1].altitude_m;
  EXPECT_THROW(analyze_extremes(backwards), std::invalid_argument);
  try {
    analyze_extremes(alternating({1.0, 2.0}, Type::Min));
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 points"), std::string::npos) << e.what();
  }
  const auto issue = find_selection_issue(alternating({1.0, 0.5, 2.0}, Type::Min));  // MAX 0.5 below MIN 1
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->index, 1u);
  EXPECT_EQ(issue->field, "value");
}

TEST(SelectEnvelopeExtremes, RejectsBadRecordsAndParameters) {
  EXPECT_THROW(local_extremes({0, 1, 2}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(local_extremes({0, 2, 1}, {0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(local_extremes({0, 1, 2}, {0, NAN, 0}), std::invalid_argument);
  EnvelopeSelection bad;
  bad.min_excursion_fraction = 1.0;
  EXPECT_THROW(select_envelope_extremes({0, 1, 2}, {0, 1, 0}, bad), std::invalid_argument);
  bad = {};
  bad.min_separation_m = -1.0;
  EXPECT_THROW(select_envelope_extremes({0, 1, 2}, {0, 1, 0}, bad), std::invalid_argument);
}

// ---- CR-326 Fig. 27 -----------------------------------------------------------------------------

// CR-326 Fig. 27: 1st bending (eta1), penetration with lift growth (PWLG), 70 s band, profile 1:
// the printed MAX/MIN list ("PROFILE 1, ALTITUDE VS. RESPONSE-PENETRATION W/ LIFT GROWTH 70 SEC
// F.T."). `checked` is the SEQ check mark. The OCR shows marks (as v, L, ~, -, ,) on all rows
// but 11213, 11363, 11713, 11763 and 12138; 12138 (the MAX that opens the swing after 11.8 km)
// must be checked too, or 11488 and 12363 would be two MINs in a row: its mark is taken as lost.
struct Fig27Row {
  double altitude_m, value;
  Type type;
  bool checked;
};
const std::vector<Fig27Row> kFig27 = {
    {8650, 1.4236685e-02, Type::Min, true},   {9013, 1.6253431e-02, Type::Max, true},
    {9150, 1.5516338e-02, Type::Min, true},   {9350, 1.7583695e-02, Type::Max, true},
    {9550, 1.4879114e-02, Type::Min, true},   {9800, 1.7586579e-02, Type::Max, true},
    {10100, 1.4719502e-02, Type::Min, true},  {10300, 1.7422382e-02, Type::Max, true},
    {10413, 1.6598139e-02, Type::Min, true},  {10588, 1.8822923e-02, Type::Max, true},
    {10800, 1.4252848e-02, Type::Min, true},  {10963, 1.6313982e-02, Type::Max, true},
    {11213, 1.3918215e-02, Type::Min, false}, {11363, 1.4252233e-02, Type::Max, false},
    {11488, 1.3826443e-02, Type::Min, true},  {11713, 1.5162708e-02, Type::Max, false},
    {11763, 1.5131807e-02, Type::Min, false}, {12138, 2.1063884e-02, Type::Max, true},
    {12363, 1.9139434e-02, Type::Min, true},  {12625, 2.2622252e-02, Type::Max, true},
    {12925, 1.9387416e-02, Type::Min, true},  {13200, 2.0582911e-02, Type::Max, true},
    {13575, 1.9290858e-02, Type::Min, true},  {13725, 2.0205618e-02, Type::Max, true},
};

std::vector<ExtremePoint> fig27_checked() {
  std::vector<ExtremePoint> points;
  for (const Fig27Row& r : kFig27) {
    if (r.checked) points.push_back({r.altitude_m, r.value, r.type});
  }
  return points;
}

TEST(CR326Fig27, StatisticsOfTheCheckedExtremes) {
  const std::vector<ExtremePoint> points = fig27_checked();
  ASSERT_EQ(points.size(), 20u);
  const ExcursionStatistics s = analyze_extremes(points);
  std::printf("CR-326 Fig. 27 (eta1, PWLG, 70 s): %zu points, %zu excursions\n", s.points.size(), s.count);
  std::printf("  excursions (ascending):");
  for (const double x : s.excursions) std::printf(" %.4e", x);
  std::printf("\n  Gumbel x = %.5e + %.5e y; local average %.6e; expected max excursion %.5e\n", s.gumbel_a,
              s.gumbel_b, s.local_average, s.expected_max_excursion);
  std::printf("  expected max %.6e; observed max %.6e\n", s.expected_max, s.observed_max);

  EXPECT_EQ(s.count, 19u);
  const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
      [](const ExtremePoint& a, const ExtremePoint& b) { return a.value < b.value; });
  EXPECT_GT(s.local_average, lo->value);
  EXPECT_LT(s.local_average, hi->value);
  EXPECT_DOUBLE_EQ(s.observed_max, 2.2622252e-02);  // 12625 m
  EXPECT_GT(s.gumbel_b, 0.0);  // larger excursions are rarer
  // The expected max lies in the swing that holds the observed max: above the MIN before it
  // (12363 m) and below the peak. It falls short of the peak because the local average spans
  // the whole window, while the peak rides on the response's rise after 11.8 km.
  EXPECT_GT(s.expected_max, 1.9139434e-02);
  EXPECT_LT(s.expected_max, s.observed_max);
  // Computed independently from the table (a short script over the 20 values).
  EXPECT_NEAR(s.local_average, 1.75152217e-02, 1e-10);
  EXPECT_NEAR(s.expected_max, 2.0375951e-02, 1e-8);
}

TEST(CR326Fig27, AutomaticSelectionMatchesTheCheckMarks) {
  // The printed list is itself the record's turning points; feeding it through the filter with
  // the default parameters (and the record ends, which CR-326 lists) picks the checked rows.
  std::vector<double> h, v;
  for (const Fig27Row& r : kFig27) {
    h.push_back(r.altitude_m);
    v.push_back(r.value);
  }
  EnvelopeSelection selection;
  selection.include_record_ends = true;
  const auto candidates = local_extremes(h, v, true);
  ASSERT_EQ(candidates.size(), kFig27.size());
  const auto selected = filter_envelope_extremes(candidates, selection);
  const auto checked = fig27_checked();
  ASSERT_EQ(selected.size(), checked.size());
  for (std::size_t k = 0; k < checked.size(); ++k) {
    EXPECT_EQ(selected[k].altitude_m, checked[k].altitude_m) << k;
    EXPECT_EQ(selected[k].type, checked[k].type) << k;
  }
  // The documented calibration range of min_excursion_fraction.
  for (const double f : {0.2, 0.32}) {
    selection.min_excursion_fraction = f;
    selection.min_range_fraction = 0.0;
    EXPECT_EQ(filter_envelope_extremes(candidates, selection).size(), 20u) << f;
  }
  selection.min_excursion_fraction = 0.1;  // keeps the 11213/11363 wiggle
  EXPECT_EQ(filter_envelope_extremes(candidates, selection).size(), 22u);
}

TEST(EnvelopeSelectionRules, EachNamesItsFieldAsTheJobsSelectionDoes) {
  const auto path_of = [](const auto& settings) {
    try {
      settings.validate();
    } catch (const ParameterError& e) {
      return e.path();
    }
    return std::string("accepted");
  };
  EnvelopeSelection s;
  EXPECT_EQ(path_of(s), "accepted");
  s.min_excursion_fraction = 1.0;
  EXPECT_EQ(path_of(s), "/min_excursion_fraction");
  s = {};
  s.min_range_fraction = -0.1;
  EXPECT_EQ(path_of(s), "/min_range_fraction");
  s = {};
  s.min_separation_m = std::nan("");
  EXPECT_EQ(path_of(s), "/min_separation_m");
  PairingOptions p;
  EXPECT_EQ(path_of(p), "accepted");
  p.match_tolerance_m = -1.0;
  EXPECT_EQ(path_of(p), "/match_tolerance_m");
  p = {};
  p.selection.min_excursion_fraction = 2.0;
  EXPECT_EQ(path_of(p), "/min_excursion_fraction");
  // The selection functions apply the same rule.
  EXPECT_THROW(select_envelope_extremes({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}, s), ParameterError);
}

}  // namespace
}  // namespace aeroresp::statistics
