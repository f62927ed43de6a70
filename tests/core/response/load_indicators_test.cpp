// Load indicators as coordinates of every response route: lateral displacement
// and acceleration at stations, the bending moment by the mode-displacement method, the angles
// of attack. Each is checked against an independent route, not against itself.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/dynamics/gust_entry_response.hpp"
#include "core/gust/coupled_gust_sweep.hpp"
#include "core/response/band_kernel_bank.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/response/direct_wind_response.hpp"
#include "core/frequency_domain/forcing_transform.hpp"
#include "core/frequency_domain/frequency_response.hpp"
#include "core/frequency_domain/impulse_response_transform.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/response/output_kernel.hpp"
#include "core/frequency_domain/turbulence_response.hpp"
#include "tests/support/catalog_fixtures.hpp"

namespace aeroresp::response {
namespace {

using aero::Representation;
constexpr Representation kRepresentations[] = {Representation::InstantaneousImmersion, Representation::PurePenetration,
                                    Representation::PenetrationWithLiftGrowth};

const vehicle::Vehicle& saturn_c5_like() { return *aeroresp::testing::catalog_vehicle("saturn-c5-like"); }

// A vehicle like the catalog's whose every mode carries a made-up bending-moment table, so the
// moment's plumbing is tested whatever the catalog gives.
vehicle::Vehicle with_moments() {
  vehicle::Vehicle v = saturn_c5_like();
  for (auto& band : v.bands) {
    for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
      const double length = v.body.length_m();
      std::vector<double> x, moment;
      for (int k = 0; k <= 20; ++k) {
        x.push_back(length * k / 20.0);
        moment.push_back(1e7 * (m + 1.0) * std::sin(std::numbers::pi * (m + 1.0) * k / 20.0));
      }
      band.bending_modes[m].bending_moment_nm = numerics::CubicSpline(x, moment);
    }
  }
  v.stations.push_back({"mid_body", 0.5 * v.body.length_m()});
  return v;
}

double peak_magnitude(const std::vector<double>& v) {
  double p = 0.0;
  for (const double x : v) p = std::max(p, std::abs(x));
  return p;
}

TEST(LoadIndicators, StationsAreNamesOrMetres) {
  const std::vector<vehicle::NamedStation> stations{{"instrument_unit", 20.0}};
  EXPECT_EQ(station_of(stations, "instrument_unit"), 20.0);
  EXPECT_EQ(station_of(stations, "45.5"), 45.5);
  EXPECT_FALSE(station_of(stations, "nowhere"));
  EXPECT_FALSE(station_of(stations, "12m"));
  EXPECT_FALSE(station_of(stations, "nan"));
  const auto& band = *saturn_c5_like().band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, saturn_c5_like().body);
  const auto why = coordinate_problem(model, band, stations, "lateral_acceleration@nowhere");
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("instrument_unit"), std::string::npos) << *why;  // the known stations are listed
  EXPECT_FALSE(coordinate_problem(model, band, stations, "lateral_acceleration@instrument_unit"));
}

// Naming an output reads the model's coordinates and flags alone: the outline (no matrices)
// gives every output, and every problem, of the assembled model, to the bit.
TEST(LoadIndicators, AnOutlineOfTheModelNamesEveryOutputAsTheModelDoes) {
  const auto v = with_moments();
  std::vector<std::string> names = {"y0", "phi", "eta1", "eta2", "eta3", "eta4", "xi1", "xi2", "xi3", "beta_c", "beta_e",
                                    "beta_c_dd", "beta_c_4d", "alpha", "q_alpha", "alpha_wind", "alpha_sensor",
                                    "nonsense", "eta9", "lateral_displacement@nowhere", "lateral_acceleration@12m"};
  for (const auto& s : v.stations) {
    for (const char* prefix : {"lateral_displacement@", "lateral_acceleration@", "bending_moment@"}) names.push_back(prefix + s.name);
  }
  names.push_back("bending_moment@33.5");
  std::size_t valid = 0;
  for (const vehicle::Vehicle& vehicle : {saturn_c5_like(), v}) {
    for (const auto& band : vehicle.bands) {
      const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
      const auto outline = dynamics::model_outline(band);
      for (const auto& name : names) {
        const auto full = output_coordinate(model, band, name, vehicle.stations);
        const auto light = output_coordinate(outline, band, name, vehicle.stations);
        ASSERT_EQ(full.has_value(), light.has_value()) << name;
        EXPECT_EQ(coordinate_problem(model, band, vehicle.stations, name),
                  coordinate_problem(outline, band, vehicle.stations, name)) << name;
        if (!full) continue;
        ++valid;
        EXPECT_EQ(full->unit, light->unit) << name;
        EXPECT_EQ(full->state_row, light->state_row) << name;
        EXPECT_EQ(full->acceleration_row, light->acceleration_row) << name;
        EXPECT_EQ(full->wind_feedthrough, light->wind_feedthrough) << name;
      }
    }
  }
  EXPECT_GT(valid, 200u);
}

TEST(LoadIndicators, BendingMomentIsTheModeDisplacementSum) {
  const auto v = with_moments();
  const auto& band = *v.band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, v.body);
  const double x = 0.5 * v.body.length_m();
  const auto c = output_coordinate(model, band, "bending_moment@mid_body", v.stations);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->unit, "N m");
  for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
    EXPECT_DOUBLE_EQ(c->state_row[model.index_of("eta" + std::to_string(m + 1))],
                     band.bending_modes[m].bending_moment_nm.value(x));
  }
  EXPECT_EQ(c->state_row.sum(), c->state_row.segment(model.index_of("eta1"), band.bending_modes.size()).sum());
  // Without moment tables the coordinate does not exist, and the reason says so.
  const auto plain = dynamics::assemble_equations_of_motion(*saturn_c5_like().band_at(70.0), saturn_c5_like().body);
  vehicle::VehicleBand bare = *saturn_c5_like().band_at(70.0);
  for (auto& m : bare.bending_modes) m.bending_moment_nm = {};
  EXPECT_FALSE(output_coordinate(plain, bare, "bending_moment@30", {}));
  EXPECT_NE(coordinate_problem(plain, bare, {}, "bending_moment@30")->find("bending_moment"), std::string::npos);
}

// The transform of an acceleration is (i 2 pi f)^2 times the displacement's, on all three
// frequency-domain routes (modal, LU resolvent, the transform of the time-domain kernel).
TEST(LoadIndicators, AccelerationTransformIsMinusOmegaSquaredTimesTheDisplacements) {
  const auto& band = *saturn_c5_like().band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, saturn_c5_like().body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(saturn_c5_like(), band);
  const auto out = output_map(model, band, {"lateral_displacement@25", "lateral_acceleration@25", "lateral_acceleration@95"});
  const auto f = frequency_grid(0.05, 10.0, 40, true);
  dynamics::GustEntryOptions settings;
  settings.duration_s = 60.0;
  for (const auto rep : kRepresentations) {
    const auto u = impulsive_forcing_transform_direct(model, growth, rep, f);
    const auto modal = frequency_response(sys, out, u, f);
    const auto lu = resolvent_frequency_response(sys, out, u, f);
    const auto impulse = dynamics::gust_entry_response(model, sys, growth, rep, aero::WindInput::Impulse, settings);
    const auto time_domain = impulsive_response_transform(model, sys, growth, rep, impulse, out, f).response;
    for (Eigen::Index k = 0; k < modal.cols(); ++k) {
      const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f[static_cast<std::size_t>(k)]);
      const auto expected = s * s * modal(0, k);
      EXPECT_LT(std::abs(modal(1, k) - expected), 1e-8 * std::abs(expected) + 1e-14) << f[k];
      for (Eigen::Index i = 1; i < 3; ++i) {
        EXPECT_LT(std::abs(lu(i, k) - modal(i, k)), 1e-8 * std::abs(modal(i, k))) << f[k];
        // The time-domain route resolves the kernel at its 2-4 ms steps: 1e-4 of the output's scale.
        EXPECT_LT(std::abs(time_domain(i, k) - modal(i, k)), 1e-3 * modal.row(i).cwiseAbs().maxCoeff())
            << aero::representation_code(rep) << " " << out.names[i] << " " << f[k];
      }
    }
  }
}

// The Duhamel route (kernels, their deltas and the Simpson end term) against the direct
// integration of the state space driven by the wind's forces, whose rates give the
// accelerations with the forcing in them: an independent route for every indicator.
TEST(LoadIndicators, DuhamelAndDirectRoutesAgreeForEveryIndicator) {
  const auto v = with_moments();
  const auto& band = *v.band_at(70.0);
  std::vector<double> h, w;
  for (double a = 2350.0; a <= 14000.0; a += 25.0) {
    h.push_back(a);
    w.push_back(0.002 * (a - 2350.0) + 3.0 * std::sin(a / 400.0) + 1.5 * std::sin(a / 90.0));
  }
  const wind::WindProfile profile(h, w);
  const std::vector<std::string> coords{"lateral_displacement@25", "lateral_acceleration@25", "lateral_acceleration@mid_body",
                                        "bending_moment@mid_body", "alpha", "alpha_sensor", "q_alpha"};
  WindResponseOptions s;
  const auto kernels = band_impulse_responses(v, band, {kRepresentations[0], kRepresentations[1], kRepresentations[2]},
                                              record_duration_s(band, profile) + 1e-9, s);
  BandKernelBank bank(v, band, {kRepresentations[0], kRepresentations[1], kRepresentations[2]}, coords, s, kernels, profile.min_altitude_m());
  const auto banked = bank.respond(profile);
  for (const auto rep : kRepresentations) {
    const std::string code(aero::representation_code(rep));
    const auto duhamel = band_wind_response(v, band, profile, {rep}, coords, s, &kernels);
    const auto direct = direct_wind_response(v, band, profile, rep, coords, s);
    for (const auto& c : coords) {
      const auto& a = duhamel.responses.at(code).at(c);
      const auto& b = direct.at(c);
      const auto& fft = banked.responses.at(code).at(c);
      ASSERT_EQ(a.size(), b.size());
      double worst = 0.0, worst_bank = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k) {
        worst = std::max(worst, std::abs(a[k] - b[k]));
        worst_bank = std::max(worst_bank, std::abs(fft[k] - a[k]));
      }
      std::printf("%s %s: Duhamel and direct differ by %.2e of peak\n", code.c_str(), c.c_str(), worst / peak_magnitude(b));
      // Displacement-like rows as the model coordinates (1e-5); accelerations, convolved by parts
      // against the wind's rate (central differences of the table), to about 1.5e-4.
      const double tolerance = c.starts_with("lateral_acceleration") ? 5e-4 : 1e-5;
      EXPECT_LT(worst, tolerance * peak_magnitude(b)) << code << " " << c;
      EXPECT_LT(worst_bank, 1e-9 * peak_magnitude(b)) << code << " " << c;  // the ensemble's FFT bank sums the same
    }
  }
}

// The coupled sweep's maxima through output coordinates: a model coordinate's equal the
// index-based route's, and an acceleration's are (2 pi f_g)^2 times the displacement's for a
// long sinusoid once the transient has died (the steady harmonic response dominates).
TEST(LoadIndicators, CoupledSweepTakesOutputCoordinates) {
  const auto& band = *saturn_c5_like().band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, saturn_c5_like().body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(saturn_c5_like(), band);
  dynamics::GustEntryOptions settings;
  settings.duration_s = 40.0;
  const auto impulse = dynamics::gust_entry_response(model, sys, growth, Representation::PurePenetration,
                                                     aero::WindInput::Impulse, settings);
  const gust::SinusoidalGust g{1.0, 2000.0, 3, band.velocity_mps};
  gust::CoupledSweepOptions cs;
  cs.tail_s = 2.0;
  const auto n = static_cast<Eigen::Index>(model.size());
  const auto by_index = gust::coupled_sinusoid_maxima(impulse.trajectory, n, {model.index_of("eta1")}, g, cs);
  const auto by_output = gust::coupled_sinusoid_maxima(impulse, {*output_coordinate(model, band, "eta1")}, g, cs);
  EXPECT_EQ(by_index[0].value, by_output[0].value);
  EXPECT_EQ(by_index[0].time_s, by_output[0].time_s);
  const auto both = gust::coupled_sinusoid_maxima(
      impulse, {*output_coordinate(model, band, "lateral_acceleration@25"), *output_coordinate(model, band, "lateral_displacement@25")},
      g, cs);
  EXPECT_GT(both[0].value, 0.0);
  EXPECT_TRUE(std::isfinite(both[0].value));
  // An acceleration (convolved by parts against W') against the second difference of the
  // displacement's history on the sweep's own grid: eta1's acceleration, a row built here.
  OutputCoordinate eta1_accel = *output_coordinate(model, band, "lateral_acceleration@25");
  eta1_accel.acceleration_row.setZero();
  eta1_accel.acceleration_row[model.index_of("eta1")] = 1.0;
  const auto by_parts = gust::coupled_sinusoid_maxima(impulse, {eta1_accel}, g, cs);
  const auto history = gust::coupled_sinusoid_response(impulse.trajectory, n, model.index_of("eta1"), g, cs);
  double second_difference = 0.0;
  for (std::size_t k = 1; k + 1 < history.response.size(); ++k) {
    const double d2 = (history.response[k + 1] - 2.0 * history.response[k] + history.response[k - 1]) /
                      (history.step_s * history.step_s);
    second_difference = std::max(second_difference, std::abs(d2));
  }
  std::printf("coupled sweep, eta1'' max: by parts %.6g, second difference %.6g\n", by_parts[0].value, second_difference);
  EXPECT_NEAR(by_parts[0].value, second_difference, 2e-3 * second_difference);
}

// The coupled sweep's prepared kernels: a coordinate's kernel tabulated once at the trajectory's
// times and then sampled gives the very numbers the trajectory gives (displacement, velocity
// part, acceleration by parts, feedthrough), at any step, and so the same maxima.
TEST(LoadIndicators, KernelTablesSampleAsTheTrajectoryDoes) {
  const auto& band = *saturn_c5_like().band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, saturn_c5_like().body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(saturn_c5_like(), band);
  dynamics::GustEntryOptions settings;
  settings.duration_s = 30.0;
  const auto impulse = dynamics::gust_entry_response(model, sys, growth, Representation::PenetrationWithLiftGrowth,
                                                     aero::WindInput::Impulse, settings);
  std::vector<OutputCoordinate> outputs;
  for (const char* name : {"eta1", "alpha", "alpha_sensor", "q_alpha", "lateral_acceleration@25", "beta_c"}) {
    outputs.push_back(*output_coordinate(model, band, name));
  }
  std::vector<OutputKernelTable> tables;
  for (const auto& o : outputs) tables.push_back(output_kernel_table(impulse, o));
  for (const double dt : {0.004, 0.0031}) {
    const std::size_t count = static_cast<std::size_t>(20.0 / dt);
    for (std::size_t c = 0; c < outputs.size(); ++c) {
      SampledKernel from_trajectory{std::vector<double>(count), {}, 0.0}, from_table;
      sample_output_kernel(impulse, outputs[c], dt, from_trajectory);
      sample_output_kernel(tables[c], dt, count, from_table);
      EXPECT_EQ(from_table.samples, from_trajectory.samples) << outputs[c].name;
      EXPECT_EQ(from_table.rate_samples, from_trajectory.rate_samples) << outputs[c].name;
      EXPECT_EQ(from_table.feedthrough, from_trajectory.feedthrough) << outputs[c].name;
    }
  }
  EXPECT_TRUE(tables[4].has_rate());
  EXPECT_FALSE(tables[0].has_rate());
  const gust::SinusoidalGust g{1.0, 900.0, 3, band.velocity_mps};
  gust::CoupledSweepOptions cs;
  cs.tail_s = 2.0;
  const auto direct = gust::coupled_sinusoid_maxima(impulse, outputs, g, cs);
  const auto prepared = gust::coupled_sinusoid_maxima(tables, g, cs);
  ASSERT_EQ(prepared.size(), direct.size());
  for (std::size_t c = 0; c < direct.size(); ++c) {
    EXPECT_EQ(prepared[c].value, direct[c].value) << outputs[c].name;
    EXPECT_EQ(prepared[c].time_s, direct[c].time_s) << outputs[c].name;
  }
  // A record longer than the tables is refused, as for the trajectory.
  const gust::SinusoidalGust longer{1.0, 900.0, 60, band.velocity_mps};
  EXPECT_THROW(gust::coupled_sinusoid_maxima(tables, longer, cs), std::invalid_argument);
}

// Accelerations have no steady state (zero at f = 0) and turbulence RMS of an acceleration is
// the spectral moment of order 4 of the displacement: sigma_a^2 = int (2 pi f)^4 |H_y|^2 S df.
TEST(LoadIndicators, TurbulenceAccelerationRmsIsTheFourthSpectralMomentOfTheDisplacement) {
  const auto& band = *saturn_c5_like().band_at(70.0);
  wind::TurbulenceSpectrum spectrum{wind::TurbulenceForm::VonKarman, 2.0, 300.0};
  const auto f = frequency_grid(0.01, 20.0, 2000, true);
  const auto r = band_turbulence_response(saturn_c5_like(), band, spectrum, {Representation::PenetrationWithLiftGrowth},
                                          {"lateral_displacement@25", "lateral_acceleration@25"}, f);
  const auto& spectra = r.representations.at(Representation::PenetrationWithLiftGrowth);
  double moment4 = 0.0;
  for (std::size_t k = 0; k + 1 < f.size(); ++k) {
    const auto g = [&](std::size_t j) { return std::pow(2.0 * std::numbers::pi * f[j], 4) * spectra.psd[0][j]; };
    moment4 += 0.5 * (g(k) + g(k + 1)) * (f[k + 1] - f[k]);
  }
  double accel2 = 0.0;
  for (std::size_t k = 0; k + 1 < f.size(); ++k) accel2 += 0.5 * (spectra.psd[1][k] + spectra.psd[1][k + 1]) * (f[k + 1] - f[k]);
  EXPECT_NEAR(accel2, moment4, 1e-9 * moment4);
  ASSERT_TRUE(r.steady_state[1]);
  EXPECT_EQ(*r.steady_state[1], 0.0);
}


// An acceleration alone settles as its velocity does: a window that opens while the bending
// still rings is not called converged because the acceleration's displacement kernel is zero.
TEST(LoadIndicators, AnAccelerationSettlesWithItsVelocity) {
  const auto& v = saturn_c5_like();
  const auto& band = *v.band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, v.body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(v, band);
  dynamics::GustEntryOptions settings;
  settings.duration_s = 20.0;
  const auto impulse = dynamics::gust_entry_response(model, sys, growth, Representation::PurePenetration,
                                                     aero::WindInput::Impulse, settings);
  SampledKernel kernel{std::vector<double>(4000), {}, 0.0};
  sample_output_kernel(impulse, *output_coordinate(model, band, "lateral_acceleration@25"), 0.004, kernel);
  EXPECT_EQ(settle_time_s(kernel.samples, 0.004, 0.05), 0.0);  // no displacement part
  EXPECT_GT(settle_time_s(kernel, 0.004, 0.05), 1.0);         // the velocity rings for seconds
}

}  // namespace
}  // namespace aeroresp::response
