#pragma once
// CSV tables of a turbulence_response result (api/outputs/csv_writer.hpp's conventions: RFC 4180,
// units in brackets): "statistics" (rms, N0, level exceeded and ratios per band, representation
// and coordinate, with the tails), "adequacy" (the adequacy-of-immersion table per mode) and
// "spectra" (frequency, input PSD, |H|, phase and PSD of every representation and coordinate).

#include <vector>

#include <nlohmann/json.hpp>

#include "api/outputs/csv_writer.hpp"

namespace aeroresp::api::csv {

std::vector<Table> turbulence_response_tables(const nlohmann::json& result);

}  // namespace aeroresp::api::csv
