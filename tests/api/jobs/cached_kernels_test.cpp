// The cache's binary forms round-trip exactly and refuse malformed bytes; cached computations
// count a miss then a hit, and their key follows every input that changes the numbers.

#include "api/jobs/cached_kernels.hpp"

#include <functional>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "tests/support/memory_result_cache.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

dynamics::GustEntryResponse sample_response() {
  dynamics::GustEntryResponse r;
  r.forcing_end_s = 0.26;
  r.initial_state = Eigen::VectorXd::LinSpaced(4, -1.0, 2.0);
  r.trajectory.time_s = {0.0, 0.1, 0.3};
  r.trajectory.states = Eigen::MatrixXd::Random(4, 3);
  return r;
}

TEST(CachedKernels, GustEntryResponseRoundTripsBitForBit) {
  const auto r = sample_response();
  const auto back = decode_gust_entry_response(encode_gust_entry_response(r));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->forcing_end_s, r.forcing_end_s);
  EXPECT_EQ(back->initial_state, r.initial_state);
  EXPECT_EQ(back->trajectory.time_s, r.trajectory.time_s);
  EXPECT_EQ(back->trajectory.states, r.trajectory.states);
  EXPECT_EQ(back->trajectory.rates.size(), 0);
}

// With rates (load indicators of acceleration) only z'' is stored; z' comes back from the states exactly.
TEST(CachedKernels, RatesRoundTripFromTheirLowerHalf) {
  auto r = sample_response();
  r.trajectory.rates.resize(4, 3);
  r.trajectory.rates.topRows(2) = r.trajectory.states.bottomRows(2);
  r.trajectory.rates.bottomRows(2) = Eigen::MatrixXd::Random(2, 3);
  const auto bytes = encode_gust_entry_response(r);
  EXPECT_LT(bytes.size(), encode_gust_entry_response(sample_response()).size() + 8 * 6 + 16);  // 2 rows more, not 4
  const auto back = decode_gust_entry_response(bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->trajectory.rates, r.trajectory.rates);
}

TEST(CachedKernels, MalformedBytesAreRefused) {
  const std::string bytes = encode_gust_entry_response(sample_response());
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_FALSE(decode_gust_entry_response(bytes.substr(0, cut))) << cut;
  }
  EXPECT_FALSE(decode_gust_entry_response(bytes + "x"));
  EXPECT_FALSE(decode_growth_series(std::string(3, '\xff')));
}

TEST(CachedKernels, GrowthSeriesRoundTrips) {
  aero::GrowthSeries s{{1.0, 2.0}, {3.0, 4.0}, {{5.0, 6.0}, {7.0, 8.0}}};
  const auto back = decode_growth_series(encode_growth_series(s));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->normal_force, s.normal_force);
  EXPECT_EQ(back->moment, s.moment);
  EXPECT_EQ(back->modal, s.modal);
}

json impulse_job(json vehicle) {
  return {{"kind", "impulse_response"}, {"vehicle", std::move(vehicle)}, {"flight_time_s", 70},
          {"input", "impulse"}, {"duration_s", 1.0}, {"aero", {"PP"}}, {"include_events", false}};
}

TEST(CachedKernels, SecondIdenticalJobHitsAndGivesTheSameNumbers) {
  aeroresp::testing::MemoryResultCache cache;
  JobContext first_context({}, &cache), second_context({}, &cache);
  const json first = run_job(impulse_job("saturn-c5-like"), first_context);
  const json second = run_job(impulse_job("saturn-c5-like"), second_context);
  EXPECT_EQ(first.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  EXPECT_EQ(second.at("cache"), (json{{"hits", 1}, {"misses", 0}}));
  EXPECT_EQ(first.at("responses"), second.at("responses"));
}

TEST(CachedKernels, AChangedBandParameterMissesEvenUnderTheSameName) {
  aeroresp::testing::MemoryResultCache cache;
  json vehicle = *catalog_vehicle_document("saturn-c5-like");
  JobContext context({}, &cache);
  run_job(impulse_job(vehicle), context);
  for (auto& band : vehicle.at("bands")) {
    if (band.at("flight_time_s") == 70) band.at("bending_modes")[0]["damping_ratio"] = 0.02;
  }
  JobContext changed({}, &cache);
  const json result = run_job(impulse_job(vehicle), changed);
  EXPECT_EQ(result.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  // Another band's change does not touch this band's entry.
  for (auto& band : vehicle.at("bands")) {
    if (band.at("flight_time_s") == 80) band.at("mass_kg") = band.at("mass_kg").get<double>() * 1.01;
  }
  JobContext unrelated({}, &cache);
  EXPECT_EQ(run_job(impulse_job(vehicle), unrelated).at("cache"), (json{{"hits", 1}, {"misses", 0}}));
}

// Every number of the vehicle document that reaches the parsed band or body is in the band's key
// material: perturbing any one (where the vehicle still parses) changes the key, except the
// fields the model never reads (the band's atmosphere and axial acceleration, documentation
// beside the given speed and dynamic pressure), which must not split entries.
void perturb_each_number(json& value, const std::string& path, const std::function<void(const std::string&)>& check) {
  if (value.is_number()) {
    const json kept = value;
    value = value.get<double>() * 1.013 + 1e-3;
    check(path);
    value = kept;
  } else if (value.is_structured()) {
    if (value.is_object()) {
      for (auto& [key, member] : value.items()) perturb_each_number(member, path + "/" + key, check);
    } else {
      for (std::size_t i = 0; i < value.size(); ++i) perturb_each_number(value[i], path + "/" + std::to_string(i), check);
    }
  }
}

TEST(CachedKernels, TheKeyFollowsEveryParsedNumberOfTheBandAndTheBody) {
  json document = *catalog_vehicle_document("saturn-c5-like");
  std::size_t band_index = 0;
  while (document.at("bands").at(band_index).at("flight_time_s") != 70) ++band_index;
  // The band by its place (the vehicle keeps the document's order): a perturbed flight time is
  // still this band, whose key it must change.
  const auto material_of = [&band_index](const json& doc) {
    const vehicle::Vehicle v = parse_vehicle(doc, "/vehicle");
    return band_key_material(v, v.bands.at(band_index)).dump();
  };
  const std::string original = material_of(document);
  std::size_t changed = 0, refused = 0;
  std::vector<std::string> unchanged;
  const auto check = [&](const std::string& path) {
    std::string material;
    try {
      material = material_of(document);
    } catch (const ProblemError&) {
      ++refused;  // a value the vehicle's rules refuse
      return;
    }
    if (material != original) ++changed; else unchanged.push_back(path);
  };
  perturb_each_number(document.at("body"), "/body", check);
  perturb_each_number(document.at("bands").at(band_index), "/band", check);
  // In the order the walk meets them (a JSON object's members by name).
  const std::vector<std::string> never_read = {"/band/axial_acceleration_mps2", "/band/density_kgpm3",
                                               "/band/speed_of_sound_mps"};
  EXPECT_EQ(unchanged, never_read);
  EXPECT_GT(changed, 100u) << refused << " refused";
  // Another band's numbers are not this band's key.
  for (auto& band : document.at("bands")) {
    if (band.at("flight_time_s") == 80) band.at("mass_kg") = band.at("mass_kg").get<double>() * 1.01;
  }
  EXPECT_EQ(material_of(document), original);
}

// Equal vehicles give equal keys however they are written: the catalog's vehicle by name and
// the same document inline share one entry.
TEST(CachedKernels, ACatalogNameAndTheSameVehicleInlineShareEntries) {
  aeroresp::testing::MemoryResultCache cache;
  JobContext by_name({}, &cache), inline_document({}, &cache);
  const json first = run_job(impulse_job("saturn-c5-like"), by_name);
  const json second = run_job(impulse_job(*catalog_vehicle_document("saturn-c5-like")), inline_document);
  EXPECT_EQ(first.at("cache"), (json{{"hits", 0}, {"misses", 1}}));
  EXPECT_EQ(second.at("cache"), (json{{"hits", 1}, {"misses", 0}}));
  EXPECT_EQ(first.at("responses"), second.at("responses"));
}

// A prepared bank's key holds the named stations: a moved station is another entry.
TEST(CachedKernels, AMovedStationIsAnotherPreparedEntry) {
  aeroresp::testing::MemoryResultCache cache;
  json vehicle = *catalog_vehicle_document("saturn-c5-like");
  json job = {{"kind", "wind_response"}, {"vehicle", vehicle}, {"flight_times_s", {70}}, {"aero", {"PWLG"}},
              {"wind", "profile-1-like"}, {"coordinates", {"eta1"}}};
  JobContext first({}, &cache), moved({}, &cache);
  run_job(job, first);
  job["vehicle"]["stations"][0]["station_m"] = job["vehicle"]["stations"][0]["station_m"].get<double>() + 0.5;
  EXPECT_EQ(run_job(job, moved).at("cache"), (json{{"hits", 1}, {"misses", 1}}));  // the bank; the PWLG kernel hits
}

TEST(CachedKernels, NumericsArePartOfTheKey) {
  aeroresp::testing::MemoryResultCache cache;
  JobContext a({}, &cache), b({}, &cache);
  run_job(impulse_job("saturn-c5-like"), a);
  json job = impulse_job("saturn-c5-like");
  job["hold"] = "first_order";
  EXPECT_EQ(run_job(job, b).at("cache").at("misses"), 1);
}

response::PreparedKernel sample_prepared(bool rate) {
  response::PreparedKernel k;
  k.representation = "PWLG";
  k.coordinate = "lateral_acceleration@instrument_unit";
  k.settle_time_s = 3.25;
  k.instantaneous = -1e-9;
  k.at_window = {1.0, -2.0, 3.5};
  k.re = {0.25, 0.5, -0.75, 1e-300};
  k.im = {0.0, -0.5, 0.125, 7.0};
  if (rate) {
    k.rate_first = 0.5;
    k.rate_at_window = {4.0, 5.0, 6.0};
    k.rate_re = {1.0, 2.0, 3.0, 4.0};
    k.rate_im = {-1.0, -2.0, -3.0, -4.0};
  }
  return k;
}

TEST(CachedKernels, PreparedKernelsRoundTripBitForBitAndRefuseMalformedBytes) {
  const std::vector<response::PreparedKernel> kernels = {sample_prepared(false), sample_prepared(true)};
  const std::string bytes = encode_prepared_kernels(kernels);
  const auto back = decode_prepared_kernels(bytes);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), kernels.size());
  for (std::size_t i = 0; i < kernels.size(); ++i) {
    const auto &a = kernels[i], &b = (*back)[i];
    EXPECT_EQ(a.representation, b.representation);
    EXPECT_EQ(a.coordinate, b.coordinate);
    EXPECT_EQ(a.settle_time_s, b.settle_time_s);
    EXPECT_EQ(a.instantaneous, b.instantaneous);
    EXPECT_EQ(a.rate_first, b.rate_first);
    EXPECT_EQ(a.at_window, b.at_window);
    EXPECT_EQ(a.re, b.re);
    EXPECT_EQ(a.im, b.im);
    EXPECT_EQ(a.rate_at_window, b.rate_at_window);
    EXPECT_EQ(a.rate_re, b.rate_re);
    EXPECT_EQ(a.rate_im, b.rate_im);
  }
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, std::size_t{8}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_FALSE(decode_prepared_kernels(bytes.substr(0, cut))) << cut;
  }
  EXPECT_FALSE(decode_prepared_kernels(bytes + "x"));
  // Another entry's bytes (another layout) are never read as prepared kernels.
  EXPECT_FALSE(decode_prepared_kernels(encode_gust_entry_response(sample_response())));
  std::string other_format = bytes;
  other_format[0] ^= 1;
  EXPECT_FALSE(decode_prepared_kernels(other_format));
}

json prepared_entry_wind_job(json coordinates) {
  return {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
          {"aero", {"II", "PWLG"}}, {"wind", "profile-1-like"}, {"coordinates", std::move(coordinates)}};
}

// A wind_response band is one prepared-kernel entry: a first run misses it (and the impulsive
// responses under it), a second hits it alone and gives the same numbers bit for bit; other
// coordinates are another entry, whose miss reuses the impulsive responses.
TEST(CachedKernels, AWindResponseBandIsOnePreparedEntry) {
  aeroresp::testing::MemoryResultCache cache;
  JobContext first_context({}, &cache), second_context({}, &cache), other_context({}, &cache);
  const json coordinates = {"eta1", "beta_c", "lateral_acceleration@instrument_unit"};
  const json first = run_job(prepared_entry_wind_job(coordinates), first_context);
  const json second = run_job(prepared_entry_wind_job(coordinates), second_context);
  EXPECT_EQ(first.at("cache"), (json{{"hits", 0}, {"misses", 3}}));  // the bank, II, PWLG
  EXPECT_EQ(second.at("cache"), (json{{"hits", 1}, {"misses", 0}}));
  EXPECT_EQ(first.at("bands"), second.at("bands"));
  const json other = run_job(prepared_entry_wind_job({"eta1", "phi"}), other_context);
  EXPECT_EQ(other.at("cache"), (json{{"hits", 2}, {"misses", 1}}));
  EXPECT_EQ(other.at("bands")[0].at("responses").at("PWLG").at("eta1"),
            first.at("bands")[0].at("responses").at("PWLG").at("eta1"));
}

}  // namespace
}  // namespace aeroresp::api
