#include "core/frequency_domain/frequency_response.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>

#include "core/parameter_error.hpp"

#include "tests/support/catalog_fixtures.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "core/frequency_domain/forcing_transform.hpp"
#include "core/frequency_domain/frequency_response_check.hpp"
#include "core/frequency_domain/impulse_response_transform.hpp"
#include "core/frequency_domain/turbulence_response.hpp"
#include "core/statistics/spectral_statistics.hpp"
#include "core/wind/turbulence_spectrum.hpp"

namespace aeroresp::response {
namespace {

using aero::Representation;
constexpr Representation kEveryRepresentation[] = {Representation::InstantaneousImmersion, Representation::PurePenetration,
                                    Representation::PenetrationWithLiftGrowth};

const vehicle::Vehicle& c5_like() { return *aeroresp::testing::catalog_vehicle("saturn-c5-like"); }

double max_abs_in_row(const Eigen::MatrixXcd& m, Eigen::Index row) { return m.row(row).cwiseAbs().maxCoeff(); }

TEST(FrequencyResponse, ModalAndLuResolventRoutesAgree) {
  const auto& band = *c5_like().band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, c5_like().body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(c5_like(), band);
  const auto out = output_map(model, band, {"y0", "phi", "eta1", "eta2", "xi1", "beta_c", "alpha", "q_alpha"});
  const auto f = frequency_grid(0.01, 20.0, 300, true);
  for (const auto rep : kEveryRepresentation) {
    const auto u = impulsive_forcing_transform(model, growth, rep, f);
    const auto modal = frequency_response(sys, out, u, f);
    const auto lu = resolvent_frequency_response(sys, out, u, f);
    for (Eigen::Index i = 0; i < modal.rows(); ++i) {
      EXPECT_LT((modal.row(i) - lu.row(i)).cwiseAbs().maxCoeff(), 1e-9 * max_abs_in_row(lu, i)) << out.names[i];
    }
  }
}

TEST(FrequencyResponse, InterpolatedForcingTransformMatchesTheDirectSums) {
  const auto& band = *c5_like().band_at(50.0);
  const auto model = dynamics::assemble_equations_of_motion(band, c5_like().body);
  const auto growth = dynamics::band_growth_functions(c5_like(), band);
  const auto f = frequency_grid(0.01, 20.0, 600, true);  // enough for the auxiliary-grid path
  for (const auto rep : {Representation::PurePenetration, Representation::PenetrationWithLiftGrowth}) {
    const auto fast = impulsive_forcing_transform(model, growth, rep, f);
    const auto direct = impulsive_forcing_transform_direct(model, growth, rep, f);
    for (Eigen::Index r = 0; r < fast.rows(); ++r) {
      EXPECT_LT((fast.row(r) - direct.row(r)).cwiseAbs().maxCoeff(), 1e-6 * max_abs_in_row(direct, r)) << model.inputs[r];
    }
    // U(0) is the integral of the impulsive forces: the steady step forces (App. III), plus the sensor's 1/U.
    const std::vector<double> zero{0.0};
    const auto u0 = impulsive_forcing_transform_direct(model, growth, rep, zero);
    const auto steady = growth.steady_state();
    EXPECT_NEAR(u0(0, 0).real(), steady.normal_force, 1e-7 * std::abs(steady.normal_force));
    EXPECT_NEAR(u0(1, 0).real(), steady.moment, 1e-7 * std::abs(steady.moment));
    EXPECT_NEAR(u0(2, 0).real(), steady.modal[0], 1e-7 * std::abs(steady.modal[0]));
    EXPECT_DOUBLE_EQ(u0(model.inputs.size() - 1, 0).real(), 1.0 / band.velocity_mps);
  }
}

// The frequency response equals the Fourier transform of the time-domain
// impulsive response (an independent route: the integrated trajectory, no transformed forcing).
TEST(FrequencyResponse, EqualsTheTransformOfTheTimeDomainImpulsiveResponse) {
  const auto& band = *c5_like().band_at(70.0);
  const auto model = dynamics::assemble_equations_of_motion(band, c5_like().body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(c5_like(), band);
  const auto out = output_map(model, band, {"phi", "eta1", "eta2", "beta_c", "alpha", "alpha_sensor"});
  const auto f = frequency_grid(0.02, 12.0, 25, true);
  dynamics::GustEntryOptions settings;
  settings.duration_s = 60.0;
  for (const auto rep : kEveryRepresentation) {
    const auto impulse = dynamics::gust_entry_response(model, sys, growth, rep, aero::WindInput::Impulse, settings);
    const auto time_route = impulsive_response_transform(model, sys, growth, rep, impulse, out, f);
    const auto freq_route = frequency_response(sys, out, impulsive_forcing_transform(model, growth, rep, f), f);
    for (Eigen::Index i = 0; i < out.state_rows.rows(); ++i) {
      const double scale = max_abs_in_row(freq_route, i);
      EXPECT_LT((time_route.response.row(i) - freq_route.row(i)).cwiseAbs().maxCoeff(), 2e-5 * scale)
          << aero::representation_code(rep) << " " << out.names[i];
      EXPECT_LT(time_route.tail.row(i).cwiseAbs().maxCoeff(), 0.05 * scale);  // the slow path root leaves a few per cent after 60 s
    }
  }
}

TEST(FrequencyResponse, ZeroFrequencyLimitIsTheIndicialSteadyState) {
  // CR-326 Tables XI, XII: y0 has no stiffness, so a step wind ends with the vehicle drifting
  // with the wind (y0' = v) and every other coordinate, the angle of attack with them, back at
  // zero. H(f -> 0) must reach those values: 0 for the outputs, 1 for the drift rate y0'.
  const auto& band = *c5_like().band_at(70.0);
  // H - H(0) ~ i f (the first moment of the impulsive response): at 1e-7 Hz it is < 1e-5 of the peak.
  const auto grid = frequency_grid(1e-7, 20.0, 400, true);
  const std::vector<std::string> names{"phi", "eta1", "eta2", "beta_c", "alpha", "q_alpha"};
  const auto r = band_turbulence_response(c5_like(), band, {}, {kEveryRepresentation[0], kEveryRepresentation[1], kEveryRepresentation[2]}, names, grid);
  const auto model = dynamics::assemble_equations_of_motion(band, c5_like().body);
  const auto sys = model.state_space();
  const auto growth = dynamics::band_growth_functions(c5_like(), band);
  OutputMap drift{{"y0_dot"}, {"m/s"}, Eigen::MatrixXd::Zero(1, sys.states()), Eigen::VectorXd::Zero(1)};
  drift.state_rows(0, static_cast<Eigen::Index>(model.size())) = 1.0;
  const auto ss = dynamics::steady_state(model, growth, aero::WindInput::Step);
  ASSERT_TRUE(ss.has_value());
  EXPECT_NEAR((*ss)[0], 1.0, 1e-6);  // the steady state's y0 slot holds y0'
  for (const auto& [rep, spectra] : r.representations) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      ASSERT_TRUE(r.steady_state[i].has_value());
      const auto row = static_cast<Eigen::Index>(i);
      const double peak = max_abs_in_row(spectra.frequency_response, row);
      EXPECT_LT(std::abs(spectra.frequency_response(row, 0) - *r.steady_state[i]), 1e-4 * peak)
          << aero::representation_code(rep) << " " << names[i];
    }
    const std::vector<double> low{1e-7};
    const auto h = frequency_response(sys, drift, impulsive_forcing_transform(model, growth, rep, low), low);
    EXPECT_NEAR(h(0, 0).real(), (*ss)[0], 1e-4) << aero::representation_code(rep);
    EXPECT_LT(std::abs(h(0, 0).imag()), 1e-3);
  }
}

TEST(FrequencyResponse, PenetrationTendsToImmersionAsTheBandVelocityGrows) {
  // PP -> II as U -> infinity (docs/design.md §1.4): the penetration delays L/U and lift-growth
  // times M R/U vanish. Same band otherwise (q, Mach and structure kept).
  const auto f = frequency_grid(0.05, 5.0, 200, true);
  const std::vector<std::string> names{"phi", "eta1", "eta2", "beta_c"};
  double previous_pp = 1e9, previous_pwlg = 1e9;
  for (const double factor : {1.0, 10.0, 100.0}) {
    auto band = *c5_like().band_at(70.0);
    band.velocity_mps *= factor;
    const auto r = band_turbulence_response(c5_like(), band, {}, {kEveryRepresentation[0], kEveryRepresentation[1], kEveryRepresentation[2]}, names, f);
    const auto& ii = r.representations.at(Representation::InstantaneousImmersion).frequency_response;
    double worst_pp = 0.0, worst_pwlg = 0.0;
    for (Eigen::Index i = 0; i < ii.rows(); ++i) {
      const double scale = max_abs_in_row(ii, i);
      const auto& pp = r.representations.at(Representation::PurePenetration).frequency_response;
      const auto& pwlg = r.representations.at(Representation::PenetrationWithLiftGrowth).frequency_response;
      worst_pp = std::max(worst_pp, (pp.row(i).cwiseAbs() - ii.row(i).cwiseAbs()).cwiseAbs().maxCoeff() / scale);
      worst_pwlg = std::max(worst_pwlg, (pwlg.row(i).cwiseAbs() - ii.row(i).cwiseAbs()).cwiseAbs().maxCoeff() / scale);
    }
    EXPECT_LT(worst_pp, previous_pp) << factor;
    EXPECT_LT(worst_pwlg, previous_pwlg) << factor;
    previous_pp = worst_pp;
    previous_pwlg = worst_pwlg;
  }
  EXPECT_LT(previous_pp, 2e-3);
  EXPECT_LT(previous_pwlg, 2e-3);
}

// Exact variance of a rational system driven by white noise: A P + P A' + q B B' = 0
// (the Lyapunov equation, solved through its Kronecker form).
double lyapunov_variance(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, double q, Eigen::Index output) {
  const auto n = a.rows();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd k(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) k.block(i * n, j * n, n, n) = a(i, j) * id + (i == j ? a : Eigen::MatrixXd::Zero(n, n));
  }
  const Eigen::MatrixXd rhs = -q * b * b.transpose();
  const Eigen::VectorXd p = k.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), n * n));
  return Eigen::Map<const Eigen::MatrixXd>(p.data(), n, n)(output, output);
}

// One lightly damped oscillator under a Dryden spectrum. Closed form: the
// Dryden lateral spectrum is white noise through (1 + sqrt(3) T s)/(1 + T s)^2, T = L/U, with a
// one-sided level 2 sigma^2 L/U per Hz (two-sided intensity q = sigma^2 L/U); the oscillator in
// series and the Lyapunov equation give the variance exactly.
TEST(FrequencyResponse, LightlyDampedOscillatorUnderDrydenMatchesItsClosedFormRms) {
  const double wn = 2.0 * std::numbers::pi * 1.2, zeta = 0.01, sigma = 2.0, scale = 300.0, u = 400.0;
  const double t = scale / u;
  dynamics::LinearSystem osc;
  osc.F = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn).finished();
  osc.G = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  OutputMap out{{"x"}, {"m"}, (Eigen::MatrixXd(1, 2) << 1.0, 0.0).finished(), Eigen::VectorXd::Zero(1)};
  const auto f = frequency_grid(1e-4, 1e3, 40000, true);
  const Eigen::MatrixXcd forcing = Eigen::MatrixXcd::Ones(1, static_cast<Eigen::Index>(f.size()));
  const auto h = frequency_response(osc, out, forcing, f);
  const wind::TurbulenceSpectrum dryden{wind::TurbulenceForm::Dryden, sigma, scale};
  std::vector<double> psd;
  for (std::size_t k = 0; k < f.size(); ++k) psd.push_back(std::norm(h(0, static_cast<Eigen::Index>(k))) * dryden.temporal_psd(f[k], u));
  const auto st = statistics::spectral_statistics(f, psd);

  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);  // [filter x1, x2, oscillator x, x']
  a(0, 1) = 1.0;
  a(1, 0) = -1.0 / (t * t);
  a(1, 1) = -2.0 / t;
  a(2, 3) = 1.0;
  a(3, 2) = -wn * wn;
  a(3, 3) = -2.0 * zeta * wn;
  a(3, 0) = 1.0 / (t * t);
  a(3, 1) = std::sqrt(3.0) / t;
  const Eigen::Vector4d b(0.0, 1.0, 0.0, 0.0);
  const double q = sigma * sigma * scale / u;
  const double exact = std::sqrt(lyapunov_variance(a, b, q, 2));
  EXPECT_NEAR(st.rms, exact, 1e-4 * exact);
  // The shaping filter alone reproduces sigma: the normalisation of the one-sided spectrum.
  Eigen::MatrixXd filter = a.topLeftCorner(2, 2);
  const Eigen::Vector2d bf(0.0, 1.0);
  const Eigen::RowVector2d c(1.0 / (t * t), std::sqrt(3.0) / t);
  Eigen::Matrix2d p;
  {
    Eigen::Matrix4d k4 = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) k4.block<2, 2>(2 * i, 2 * j) = filter(i, j) * Eigen::Matrix2d::Identity() + (i == j ? Eigen::Matrix2d(filter) : Eigen::Matrix2d::Zero());
    }
    const Eigen::Matrix2d rhs = -q * bf * bf.transpose();
    const Eigen::Vector4d sol = k4.fullPivLu().solve(Eigen::Map<const Eigen::Vector4d>(rhs.data()));
    p = Eigen::Map<const Eigen::Matrix2d>(sol.data());
  }
  EXPECT_NEAR(std::sqrt((c * p * c.transpose())(0, 0)), sigma, 1e-12 * sigma);
  // Zero crossings: the narrow-band response crosses zero near its natural frequency.
  EXPECT_NEAR(st.zero_crossing_rate_hz, 1.2, 0.05);
}

// The three-way check a turbulence_response job reports: on the 70 s band of the C-5-like vehicle
// the transform of the impulsive response and the LU resolvent agree with the modal route at 16
// frequencies up to 12 Hz; another representation's kernel in its place breaks the agreement,
// so the check can fail.
TEST(FrequencyResponseCheck, ThreeRoutesAgreeOnACatalogBandAndAWrongKernelDoesNot) {
  const auto& band = *c5_like().band_at(70.0);
  const std::vector<Representation> reps{Representation::PenetrationWithLiftGrowth};
  const std::vector<std::string> coordinates{"phi", "eta1", "beta_c"};
  const std::vector<double> grid = frequency_grid(0.01, 20.0, 200, true);
  const auto kernels = band_impulse_responses(c5_like(), band, reps, FrequencyResponseCheck::kRecordS, {});
  const FrequencyResponseCheck check = check_frequency_response(c5_like(), band, reps, coordinates, grid, kernels);
  ASSERT_EQ(check.frequency_hz.size(), 16u);
  EXPECT_DOUBLE_EQ(check.frequency_hz.front(), 0.01);
  EXPECT_NEAR(check.frequency_hz.back(), 12.0, 1e-9);
  EXPECT_TRUE(check.agrees);
  EXPECT_LE(check.impulsive_response_transform.at(reps[0]), FrequencyResponseCheck::kTolerance);
  EXPECT_LE(check.lu_resolvent.at(reps[0]), FrequencyResponseCheck::kTolerance);
  EXPECT_GE(check.record_s, 0.99 * FrequencyResponseCheck::kRecordS);

  // The impulsive response of pure penetration in place of lift growth's: the time-domain route
  // no longer matches the modal one, and the check says so.
  ImpulseResponses swapped = band_impulse_responses(c5_like(), band, {Representation::PurePenetration},
                                                    FrequencyResponseCheck::kRecordS, {});
  swapped.emplace(reps[0], swapped.begin()->second);
  const FrequencyResponseCheck wrong = check_frequency_response(c5_like(), band, reps, coordinates, grid, swapped);
  EXPECT_FALSE(wrong.agrees);
  EXPECT_GT(wrong.impulsive_response_transform.at(reps[0]), 10.0 * FrequencyResponseCheck::kTolerance);
  EXPECT_LE(wrong.lu_resolvent.at(reps[0]), FrequencyResponseCheck::kTolerance);  // the resolvent needs no kernel
}

TEST(FrequencyGrid, ItsRulesNameTheGridsField) {
  const auto path_of = [](double from, double to, std::size_t count) {
    try {
      (void)frequency_grid(from, to, count, true);
    } catch (const ParameterError& e) {
      return e.path();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(path_of(0.0, 1.0, 10), "/from");
  EXPECT_EQ(path_of(1.0, 1.0, 10), "/to");
  EXPECT_EQ(path_of(1.0, std::numeric_limits<double>::infinity(), 10), "/to");
  EXPECT_EQ(path_of(0.1, 1.0, 2), "/count");
  EXPECT_EQ(path_of(0.1, 1.0, 3), "accepted");
}

}  // namespace
}  // namespace aeroresp::response
