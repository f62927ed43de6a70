#pragma once
// JSON of the extreme-excursion statistics and ratio tables, shared by the `extremes` and
// `wind_response` jobs (CR-326 §IV, Tables III-IV).

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/statistics/extreme_excursions.hpp"
#include "core/statistics/paired_extremes.hpp"
#include "core/statistics/ratio_table.hpp"

namespace aeroresp::api {

// A number of a result, null where it is not finite (the reason stands beside it).
nlohmann::json finite_or_null(double x);

// job["selection"] (optional) -> the automatic envelope selection's parameters.
statistics::EnvelopeSelection envelope_selection_from_job(const nlohmann::json& job);
nlohmann::json extreme_point_json(const statistics::ExtremePoint& p);
nlohmann::json excursion_statistics_json(const statistics::ExcursionStatistics& s);
// {"reference": ..., "rows": [...]}; undefined ratios (reference value 0) are null.
nlohmann::json ratio_table_json(const std::string& reference, const std::vector<statistics::RatioRow>& rows);

// Paired selection of the wind-driven jobs (wind_response, wind_ensemble): job["selection"]
// with min_range_fraction 0 unless given (wind responses ride on a trend that follows the mean
// wind, so a record's range says little about its swings), plus the pairing's own fields.
statistics::PairingOptions wind_pairing_settings_from_job(const nlohmann::json& job);
// Statistics of one representation's matched points; missing values are null with "reason".
nlohmann::json extreme_summary_json(const statistics::ExtremeSummary& s);
// representation -> coordinate -> extreme_summary_json, of one band.
nlohmann::json paired_extremes_json(const statistics::BandAnalysis& analysis);
// coordinate -> {"reference", "tolerance_m", "reference_candidates", "matched_points", "dropped",
// "max_difference"}: how the envelope was paired.
nlohmann::json pairing_json(const statistics::BandAnalysis& analysis, const statistics::PairingOptions& settings);
// A ratio row; a null ratio comes with its reason in "reasons" (and the first in "reason").
nlohmann::json paired_ratio_row_json(const statistics::PairedRatioRow& row);

// coordinate -> {"converged", "settle_time_s"}: a coordinate's window is converged when it opens
// (window_opens_after_s into the record) after that coordinate's impulsive responses settled.
nlohmann::json convergence_json(double window_opens_after_s, const std::map<std::string, double>& settle_time_s);

}  // namespace aeroresp::api
