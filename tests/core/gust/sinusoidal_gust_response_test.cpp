#include "core/gust/sinusoidal_gust_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/gust/sinusoidal_gust_closed_forms.hpp"
#include "core/gust/single_mode_time_domain.hpp"

namespace aeroresp::gust {
namespace {

// Three stations in the gust at staggered delays, like a nose, an interstage and fins.
std::vector<ModalGustLoad> loads() { return {{0.01, 0.8}, {0.05, -0.3}, {0.2, 0.6}}; }

SinusoidalGust gust_at(double omega_g, double cycles) {
  const double u = 500.0;
  return {5.0, 2.0 * std::numbers::pi * u / omega_g, cycles, u};
}

double peak_of(const ModalHistory& h) {
  double p = 0.0;
  for (double v : h.displacement) p = std::max(p, std::abs(v));
  return p;
}

void expect_closed_form_matches_time_domain(double omega_g, double zeta, EntryState entry) {
  const SingleModeOscillator osc{2.0 * std::numbers::pi * 1.2, zeta};
  const auto gust = gust_at(omega_g, 3);
  const SinusoidalGustResponse exact(osc, loads(), gust, entry);
  const double end = exact.last_event_s() + 2.0;
  const auto h = integrate_single_mode(osc, loads(), gust, entry, end, 1e-3);
  const double peak = peak_of(h);
  double worst = 0.0, worst_rate = 0.0;
  for (std::size_t k = 0; k < h.time_s.size(); ++k) {
    worst = std::max(worst, std::abs(exact.displacement(h.time_s[k]) - h.displacement[k]));
    worst_rate = std::max(worst_rate, std::abs(exact.velocity(h.time_s[k]) - h.velocity[k]));
  }
  EXPECT_LT(worst, 1e-8 * peak) << "omega_g " << omega_g;
  EXPECT_LT(worst_rate, 1e-8 * peak * osc.omega_rad_s) << "omega_g " << omega_g;
  // The maximum found on the closed form is the integrated history's, to the sampling.
  const auto m = exact.max_abs_displacement();
  // The samples every 1 ms miss the true peak by up to (omega h)^2/8 of it.
  EXPECT_NEAR(m.value, peak, 2e-5 * peak);
  EXPECT_GE(m.value, peak * (1 - 1e-9));
}

TEST(SinusoidalGustResponse, ClosedFormAgreesWithTimeDomainOffResonance) {
  expect_closed_form_matches_time_domain(0.6 * 2 * std::numbers::pi * 1.2, 0.02, {});
  expect_closed_form_matches_time_domain(2.5 * 2 * std::numbers::pi * 1.2, 0.01, {});
}

TEST(SinusoidalGustResponse, ClosedFormAgreesWithTimeDomainAtResonance) {
  expect_closed_form_matches_time_domain(2 * std::numbers::pi * 1.2, 0.01, {});
}

TEST(SinusoidalGustResponse, EntryStateIsSuperposed) {
  // Linear: the response with a state at entry is the gust response plus the free one (4.48).
  const SingleModeOscillator osc{2 * std::numbers::pi * 1.2, 0.02};
  const auto gust = gust_at(0.7 * osc.omega_rad_s, 2);
  const EntryState entry{0.01, -0.05};
  const SinusoidalGustResponse both(osc, loads(), gust, entry), gust_only(osc, loads(), gust),
      free(osc, {}, gust, entry);
  for (double t : {0.0, 0.3, 1.7, 4.0}) {
    EXPECT_NEAR(both.displacement(t), gust_only.displacement(t) + free.displacement(t), 1e-14);
  }
  expect_closed_form_matches_time_domain(0.7 * osc.omega_rad_s, 0.02, entry);
  // (4.48) with damped frequency taken as omega: within O(zeta) of the exact free response.
  for (double t : {0.0, 0.4, 1.1, 3.0}) {
    EXPECT_NEAR(paper_entry_free_response(osc, entry, t), free.displacement(t), 0.05 * 0.0105 + 1e-12) << t;
  }
  EXPECT_DOUBLE_EQ(paper_entry_free_response(osc, entry, 0.0), 0.01);
}

TEST(SinusoidalGustResponse, PaperOffResonanceFormHoldsToOrderZetaWhileAllStationsAreInTheGust) {
  // (4.45)/(4.50) drop zeta^2 against 1: agreement to a few zeta of the amplitude.
  for (double zeta : {0.005, 0.02}) {
    const SingleModeOscillator osc{2 * std::numbers::pi * 1.2, zeta};
    for (double r : {0.4, 0.6, 1.8}) {
      const auto gust = gust_at(r * osc.omega_rad_s, 6);
      const SinusoidalGustResponse exact(osc, loads(), gust);
      const double amplitude = exact.max_abs_displacement().value;
      double worst = 0.0;
      for (double t = 0.25; t < gust.duration_s(); t += 0.01) {
        worst = std::max(worst, std::abs(paper_off_resonance_response(osc, loads(), gust, t) - exact.displacement(t)));
      }
      EXPECT_LT(worst, 3.0 * zeta * amplitude) << "zeta " << zeta << " r " << r;
    }
  }
}

TEST(SinusoidalGustResponse, PaperNearResonanceFormHoldsAtResonance) {
  // (4.46)/(4.51) at epsilon = 0: growth as 1 - e^{-zeta omega t} toward |sum a e^{-i omega dt}|/(2 zeta omega^2).
  const SingleModeOscillator osc{2 * std::numbers::pi * 1.2, 0.01};
  const auto gust = gust_at(osc.omega_rad_s, 60);
  const SinusoidalGustResponse exact(osc, loads(), gust);
  double worst = 0.0, steady = 0.0;
  for (double t = 0.25; t < gust.duration_s(); t += 0.01) {
    const double e = exact.displacement(t);
    worst = std::max(worst, std::abs(paper_near_resonance_response(osc, loads(), gust, t) - e));
    steady = std::max(steady, std::abs(e));
  }
  std::complex<double> sum = 0.0;
  for (const auto& l : loads()) sum += l.amplitude * std::polar(1.0, -osc.omega_rad_s * l.delay_s);
  const double limit = std::abs(sum) / (2 * 0.01 * osc.omega_rad_s * osc.omega_rad_s);
  EXPECT_LT(worst, 0.03 * limit);
  const double grown = 1.0 - std::exp(-0.01 * osc.omega_rad_s * (gust.duration_s() - 0.1));
  EXPECT_NEAR(steady, limit * grown, 0.005 * limit);
}

TEST(SinusoidalGustResponse, RejectsUnstableOrOverdampedMode) {
  const auto gust = gust_at(5.0, 2);
  EXPECT_THROW(SinusoidalGustResponse({7.0, 0.0}, loads(), gust), std::invalid_argument);
  EXPECT_THROW(SinusoidalGustResponse({7.0, -0.01}, loads(), gust), std::invalid_argument);
  EXPECT_THROW(SinusoidalGustResponse({7.0, 1.0}, loads(), gust), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::gust
