#pragma once
// What the figures of every result kind share: the names and units of the response coordinates
// (docs/design.md §2), one look per aerodynamic representation so II, PP and PWLG read the same in
// every figure, and reading result arrays that may hold nulls.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/deferred_result.hpp"
#include "api/outputs/plots/svg_plot.hpp"

namespace aeroresp::api::plots {

// "y0" -> "translation y0", "eta1" -> "1st bending η1", "beta_c" -> "control deflection β_C".
std::string coordinate_title(std::string_view coordinate);

// The unit of a coordinate from a result's "units" object ({"y0","angles","eta","xi"}); empty
// when the result does not say.
std::string coordinate_unit(const nlohmann::json& units, std::string_view coordinate);

// A fixed colour and marker per representation (II, PP, PWLG); others get palette colours.
std::string representation_color(std::string_view code, std::size_t fallback_index);
Marker representation_marker(std::string_view code);
// PP is dashed: it often lies on PWLG, which then shows through the gaps.
bool representation_dashed(std::string_view code);

// The representations present in `per_representation` (an object keyed by code), in the order
// PWLG, PP, II, then any others alphabetically.
std::vector<std::string> representation_order(const nlohmann::json& per_representation);

// object[key] without a copy, or an empty object when there is no such member (so .value()
// and .contains() on it stay safe).
const nlohmann::json& member(const nlohmann::json& object, std::string_view key);

// object[key] as a double; NaN when absent, null or not a number (a statistic that could not be
// given is null in results).
double number_or_nan(const nlohmann::json& object, std::string_view key);

// An array of numbers as doubles; null (or anything not a number) becomes NaN, so a line
// breaks there. A non-array gives an empty vector.
std::vector<double> numbers(const nlohmann::json& array);

// A flight time for a plot name: 70 -> "70s", 72.5 -> "72.5s".
std::string flight_time_tag(double flight_time_s);

// "1st", "2nd", "3rd", "4th", ...
std::string ordinal(int n);

// The decimals that give the smallest non-zero of `sizes` (a value, an interval's width) two
// significant digits, within [at_least, 12]: a ratio of 1.0000012 with a CI 1.0000008-1.0000016
// prints as such, not as "1.0000, CI 1.0000-1.0000".
int significant_decimals(std::initializer_list<double> sizes, int at_least);

// A ratio's change in percent with its sign and the given decimals: 1.021 -> "+2.1".
std::string signed_percent_change(double ratio, int decimals);

}  // namespace aeroresp::api::plots
