#pragma once
// Paired envelope selection and ratio rows of several aerodynamic representations of one
// response (CR-326 §IV, Tables III-IV). The envelope is selected once, on the
// reference representation, and every other representation contributes its turning point of
// the same type at the matching altitude, so each ratio compares the same swings.
// docs/physics/extremes.md ("Paired selection", "Ratios that can be given") has the rules.

#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/statistics/extreme_excursions.hpp"

namespace aeroresp::statistics {

struct PairingOptions {
  EnvelopeSelection selection;  // the automatic selection, applied to the reference only
  // A representation's match of a reference point lies within this distance of it, and short of
  // the reference point's neighbours of the same type. CR-326's II and PWLG turning points of
  // Figs. 25/27 lie 0-12.5 m apart; on eta2 II leads PWLG by ~37 m.
  double match_tolerance_m = 100.0;
  // The Gumbel line is a least-squares *fit* only with more excursions than its two
  // parameters; with fewer the expected maximum is not given (null with a reason).
  std::size_t min_fit_excursions = 3;
  // A ratio is given only when the reference value is at least this fraction of the
  // reference's mean excursion (the value then exceeds the typical half swing about the local
  // average: a typical swing does not cross zero). Below it the quotient is dominated by the
  // swings, not by the value, and can take any sign.
  double min_reference_swing_fraction = 0.5;

  // The selection's rule and match_tolerance_m finite and >= 0. Throws ParameterError at the
  // field's name (a job's "selection" holds them all, flat).
  void validate() const;
};

// The selection of every representation, point k of each being the same swing.
struct PairedSelection {
  std::string reference;
  std::map<std::string, std::vector<ExtremePoint>> points;  // representation -> matched points
  std::size_t reference_candidates = 0;  // the reference's turning points before filtering
  struct Dropped {
    ExtremePoint reference_point;
    std::string reason;  // "no MAX of PP within ... m" or "neighbour of an unmatched point"
  };
  std::vector<Dropped> dropped;  // reference envelope points left out of every representation
  // max over the record of |r_rep - r_ref|: the bound of |ratio - 1| (times the reference value)
  std::map<std::string, double> max_difference;
};

// `series` maps each representation to its samples at `altitude_m` (same lengths, finite,
// strictly increasing altitude). Throws std::invalid_argument for bad input or a reference not
// in `series`. Each reference point p's match in another representation is its nearest turning
// point q of the same type (within the tolerance, short of p's same-type neighbours) such that
// between p and q the reference stays at or inside p's value and the other record at or inside
// q's; a reference point that some representation cannot match is dropped from every
// representation together with a neighbour (to keep MAX/MIN alternating; at a record end the
// point alone goes).
PairedSelection select_paired_extremes(const std::vector<double>& altitude_m,
                                       const std::map<std::string, std::vector<double>>& series,
                                       const std::string& reference, const PairingOptions& settings);

// Statistics of one representation's selection that are defined with what it has: the local
// average and observed maximum from one point on, the excursions, the line and the expected
// maximum only with at least min_fit_excursions excursions. Missing values are NaN and
// `reason` says why.
struct ExtremeSummary {
  std::vector<ExtremePoint> points;
  std::vector<double> excursions;  // ascending
  std::size_t count = 0;           // excursions
  double local_average;
  double observed_max;
  double mean_excursion;  // NaN without excursions
  double gumbel_a, gumbel_b, expected_max_excursion, expected_max;
  std::string reason;  // empty when everything is given
  // The largest |value|: of the points here, of every window sample after analyze_band (loads
  // are designed to |y|, and a negative peak is as large a load as a positive one).
  double observed_abs_max = std::numeric_limits<double>::quiet_NaN();
};
ExtremeSummary summarize_extremes(const std::vector<ExtremePoint>& points, std::size_t min_fit_excursions);

// One row of a ratio table: a representation's value over the reference's. A ratio that cannot
// be given is NaN with its reason; a given ratio is finite and positive.
struct PairedRatioRow {
  double flight_time_s = 0.0;
  std::string coordinate;
  std::string representation;
  bool is_reference = false;
  double average_ratio, observed_max_ratio, expected_max_ratio;
  std::string average_reason, observed_max_reason, expected_max_reason;
  std::size_t matched_points = 0;
};

// The ratio of `value` to `reference` under the rule of PairingOptions (NaN and a reason when
// it cannot be given). `what` names the statistic in the reason.
double guarded_ratio(double value, double reference, double reference_mean_excursion, double min_fraction,
                     const std::string& what, std::string& reason);

// Everything of one coordinate in one band.
struct CoordinateAnalysis {
  PairedSelection selection;
  std::map<std::string, ExtremeSummary> summaries;  // representation -> statistics
};

// One band: per coordinate (in `coordinates` order) the paired selection and statistics, and
// one ratio row per (coordinate, representation) in `representations` order, the reference's
// own row included (its ratios are 1 when given). `responses` is
// representation -> coordinate -> samples at `altitude_m`.
struct BandAnalysis {
  std::map<std::string, CoordinateAnalysis> coordinates;
  std::vector<PairedRatioRow> rows;
};
BandAnalysis analyze_band(const std::vector<double>& altitude_m,
                          const std::map<std::string, std::map<std::string, std::vector<double>>>& responses,
                          const std::vector<std::string>& representations,
                          const std::vector<std::string>& coordinates, const std::string& reference,
                          double flight_time_s, const PairingOptions& settings);

// The analysis of a band whose statistics are withheld (an unstable band): every statistic NaN
// with `reason`, no points, one ratio row per (coordinate, representation) as analyze_band's.
BandAnalysis withheld_band_analysis(const std::vector<std::string>& representations,
                                    const std::vector<std::string>& coordinates, const std::string& reference,
                                    double flight_time_s, const std::string& reason);

}  // namespace aeroresp::statistics
