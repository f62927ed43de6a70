#pragma once
// Extreme-excursion statistics of a wind-induced response in one band window (CR-326 §IV,
// docs/design.md §1.8): envelope extremes -> excursions -> Gumbel line -> local average, expected
// and observed maximum. See docs/physics/extremes.md for the method and its decisions.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace aeroresp::statistics {

struct ExtremePoint {
  enum class Type { Max, Min };
  double altitude_m = 0.0;
  double value = 0.0;
  Type type = Type::Max;
};

// Parameters of the automatic envelope selection (select_envelope_extremes). A MAX/MIN pair is
// dropped while its excursion is below
//     gate = max(min_excursion_fraction * median(excursions of the current selection),
//                min_range_fraction * (largest - smallest candidate value)).
// The defaults reproduce the points CR-326 checked by eye beside Fig. 27 (and Fig. 33 but for
// its record ends); docs/physics/extremes.md has the calibration.
struct EnvelopeSelection {
  // Of the median excursion of the surviving selection (self-consistent: recomputed after each
  // removal). Fig. 27 is reproduced for any value in 0.2...0.33.
  double min_excursion_fraction = 0.25;
  // Of the record's range: catches wiggles that are so many that the median is itself a wiggle.
  double min_range_fraction = 0.05;
  // Adjacent extremes closer than this are also merged, whatever their excursion, as long as
  // removing them keeps the envelope (see filter_envelope_extremes).
  double min_separation_m = 0.0;
  // Count the first and last samples as extremes (CR-326's printouts start and end with them).
  // Off by default: a record end is where the window was cut, not a turning point.
  bool include_record_ends = false;

  // The fractions in [0, 1), the separation finite and >= 0. Throws ParameterError at
  // "/min_excursion_fraction", "/min_range_fraction" or "/min_separation_m" (a job's "selection").
  void validate() const;
};

// Step 1: every turning point of a sampled response. Values must be finite and altitudes
// finite and strictly increasing (same length). A run of equal samples (a plateau) counts once,
// at the middle of the run, and only if both neighbouring runs lie on the same side of it.
// The result alternates MAX/MIN by construction. A constant record has none.
// Throws std::invalid_argument naming the offending sample.
std::vector<ExtremePoint> local_extremes(const std::vector<double>& altitude_m,
                                         const std::vector<double>& values,
                                         bool include_record_ends = false);

// Step 2: the envelope filter on alternating candidates (a peak-valley filter with hysteresis,
// as in rainflow preprocessing). Repeatedly, among the adjacent pairs that are eligible
// (excursion below the gate above, or closer than min_separation_m) and whose excursion is a
// local minimum of the excursion sequence, the smallest is removed:
//   - an interior pair (i, i+1): both points go. Because e_i <= e_(i-1), e_(i+1), the pair lies
//     inside the range of its neighbours, so the surviving MAX/MIN are the more extreme ones
//     and alternation is kept; the two neighbouring excursions merge into one larger one.
//   - a pair at a record end: only the end point goes (it is less extreme than its
//     second neighbour, e_0 <= e_1 means v_2 lies beyond v_0).
// Stops when no pair is eligible, and never leaves fewer than 3 points (the fewest that give a
// line) unless given fewer. Small wiggles (a MAX barely above
// its neighbouring MIN) go first; large swings survive; this is what the check marks beside
// CR-326 Figs. 25-33 show. Throws std::invalid_argument on bad parameters or candidates that
// do not alternate.
std::vector<ExtremePoint> filter_envelope_extremes(std::vector<ExtremePoint> candidates,
                                                   const EnvelopeSelection& selection);

// Steps 1 and 2.
std::vector<ExtremePoint> select_envelope_extremes(const std::vector<double>& altitude_m,
                                                   const std::vector<double>& values,
                                                   const EnvelopeSelection& selection);

// What is wrong with a selection for analyze_extremes, if anything: `index` is the offending
// point (npos for the selection as a whole). Checks: at least 3 points (2 excursions for a
// line), finite altitudes and values, strictly increasing altitude, alternating types, and no
// MAX below a neighbouring MIN.
struct SelectionIssue {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t index = npos;
  std::string field;  // "altitude_m", "value", "type" or "" (the selection as a whole)
  std::string what;
};
std::optional<SelectionIssue> find_selection_issue(const std::vector<ExtremePoint>& points);

// Reduced variates y_m = -ln(-ln(m / (n + 1))), m = 1..n (CR-326 §IV; Gumbel's plotting
// position m/(n+1)). Ascending.
std::vector<double> gumbel_reduced_variates(std::size_t n);

// Mean of the selected values; when their count is odd (one more MAX than MIN or vice versa)
// the first and last carry weight 1/2, normalized by the sum of weights (CR-326 §IV: "this
// bias is removed with a weight factor of one-half on the first and last points").
double local_average(const std::vector<ExtremePoint>& points);

struct ExcursionStatistics {
  std::vector<ExtremePoint> points;  // the selection analysed, in altitude order
  std::vector<double> excursions;    // |v_(k+1) - v_k|, ascending: x_1..x_n
  double gumbel_a = 0.0;             // x = a + b y, least squares of x on y
  double gumbel_b = 0.0;
  double local_average = 0.0;
  double expected_max_excursion = 0.0;  // a + b y_n: the line at the largest of n
  // local_average + expected_max_excursion / 2: the local average plus half a swing.
  double expected_max = 0.0;
  // Largest selected value (signed). CR-326's responses were positive; for a response that
  // goes negative, the mirror figures are -(analysis of -response).
  double observed_max = 0.0;
  std::size_t count = 0;  // n, the number of excursions (the extremal sample size)
};

// Statistics of a selection (automatic or chosen by hand). Throws std::invalid_argument with
// find_selection_issue's reason.
ExcursionStatistics analyze_extremes(std::vector<ExtremePoint> points);

const char* type_name(ExtremePoint::Type type);  // "MAX" / "MIN"

}  // namespace aeroresp::statistics
