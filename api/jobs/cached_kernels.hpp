#pragma once
// The expensive, reusable parts of jobs — impulsive/indicial responses of a band's coupled model
// and growth-function histories — looked up in and stored to the job's cache. The key
// material is canonical JSON of everything the numbers depend on, built from the parsed values
// (never from the request's text, nor the vehicle's name): the body and the band as the core
// holds them, the representation, the input and every numerical setting, plus a format version
// to bump when the core's numbers change. Equal vehicles give equal keys however they were
// written (a catalog name or the same document inline, a default left out or given).

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "core/aero/growth_functions.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/response/band_kernel_bank.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::api {

// Bump when a change to the core alters cached numbers: old entries then simply stop matching.
inline constexpr int kKernelCacheVersion = 3;  // 2: impulsive responses keep their rates (accelerations);
                                              // 3: the free response in blocks, exponentials shared (rounding)

// {"body": {"stations_m", "radii_m"}, "band": <every field of the parsed band>}: everything a
// band's kernels and growth functions depend on (the mode shapes as normalised at the gimbal,
// the moment tables, slosh, control, engine, step schedule and window), each double written so
// that it reads back bit for bit.
nlohmann::json band_key_material(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band);

dynamics::GustEntryResponse cached_gust_entry_response(
    JobContext& context, const nlohmann::json& band_material, aero::Representation representation,
    aero::WindInput input, const dynamics::GustEntryOptions& settings,
    const std::function<dynamics::GustEntryResponse()>& compute);

// The band's impulsive responses (impulse input) for `reps`, at least `duration_s` long, through
// the cache: the kernels of every convolution with a wind or a gust. Lengths are rounded up to
// whole 10 s so that records of other lengths share entries (a longer kernel's first part is
// the same numbers). `on_kernel(done)` is called as each representation is ready.
response::ImpulseResponses cached_band_impulse_responses(
    JobContext& context, const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
    const std::vector<aero::Representation>& reps, double duration_s,
    const dynamics::GustEntryOptions& kernel_settings, const std::function<void(std::size_t)>& on_kernel = {});
// The same for a caller that still passes its job document beside the parsed vehicle (ignored:
// the key comes from `vehicle` and `band`).
response::ImpulseResponses cached_band_impulse_responses(
    JobContext& context, const nlohmann::json& job, const vehicle::Vehicle& vehicle,
    const vehicle::VehicleBand& band, const std::vector<aero::Representation>& reps, double duration_s,
    const dynamics::GustEntryOptions& kernel_settings, const std::function<void(std::size_t)>& on_kernel = {});

// A band's kernels prepared for winds starting at `start_altitude_m` (response::BandKernelBank:
// the sampled kernels' spectra, end weights and settle times), through the cache, so that a
// cached band costs one profile of an ensemble. On a miss the impulsive responses come through
// cached_band_impulse_responses (`on_kernel` as there) and the prepared kernels are stored. The
// key holds every input of the preparation: the band's material and the vehicle's named
// stations (load indicators), the representations and coordinates in order, the start altitude,
// the convolution step and settle fraction, the kernels' settings and the entry's format.
// Throws as response::BandKernelBank does.
response::BandKernelBank cached_band_kernel_bank(
    JobContext& context, const vehicle::Vehicle& vehicle,
    const vehicle::VehicleBand& band, const std::vector<aero::Representation>& reps,
    const std::vector<std::string>& coordinates, const response::WindResponseOptions& settings,
    double start_altitude_m, const std::function<void(std::size_t)>& on_kernel = {});

aero::GrowthSeries cached_growth_series(JobContext& context, const nlohmann::json& band_material,
                                        aero::GrowthMethod method, aero::Representation representation,
                                        aero::WindInput input, double dt_s, std::size_t samples,
                                        const std::function<aero::GrowthSeries()>& compute);

// What computing one representation's impulsive response of a band costs, from its sizes: the
// integration steps of `settings` (the record, the refinement), the model's states, and the body's
// lifting segments (each adds a lift-growth onset with its fine steps, and a region every forcing
// evaluation sums: the work grows as their square). Memory: the trajectory kept (every state and
// rate at every step) and its encoding for the cache.
struct BandKernelSize {
  double work = 0.0;          // ~microseconds per representation
  double memory_bytes = 0.0;  // per representation kept at once
  double steps = 0.0;
};
BandKernelSize band_kernel_size(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                const dynamics::GustEntryOptions& settings);
// The same for the kernels of a convolution (WindResponseOptions' settings) `duration_s` long.
BandKernelSize band_kernel_size(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band, double duration_s);

// Binary forms (little-endian doubles with their sizes); decode returns nothing for bytes that
// are not a well-formed encoding, which the cache then treats as a miss.
std::string encode_gust_entry_response(const dynamics::GustEntryResponse& response);
std::optional<dynamics::GustEntryResponse> decode_gust_entry_response(std::string_view bytes);
// Leads every prepared-kernel entry, so that bytes of another layout never decode as one.
inline constexpr std::uint64_t kPreparedKernelsFormat = 0x61727062616e6b31;  // "arpbank1"
std::string encode_prepared_kernels(const std::vector<response::PreparedKernel>& kernels);
std::optional<std::vector<response::PreparedKernel>> decode_prepared_kernels(std::string_view bytes);
std::string encode_growth_series(const aero::GrowthSeries& series);
std::optional<aero::GrowthSeries> decode_growth_series(std::string_view bytes);

}  // namespace aeroresp::api
