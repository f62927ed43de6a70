#include "core/gust/sinusoidal_gust_response.hpp"

#include "core/parameter_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace aeroresp::gust {
namespace {

using cd = std::complex<double>;
constexpr double kSamplesPerPeriod = 24.0;

struct Contribution {
  double time_s;
  cd forced, free;
};

}  // namespace

SinusoidalGustResponse::SinusoidalGustResponse(const SingleModeOscillator& osc, const std::vector<ModalGustLoad>& loads,
                                               const SinusoidalGust& gust, const EntryState& entry)
    : oscillator_(osc) {
  validate(gust);
  const double w = osc.omega_rad_s, z = osc.damping_ratio;
  if (!(w > 0.0) || !std::isfinite(w)) throw std::invalid_argument("mode frequency must be positive");
  if (!(z > 0.0) || !(z < 1.0)) {
    throw std::invalid_argument("total damping ratio " + std::to_string(z) +
                                " is outside (0, 1): the mode is aeroelastically unstable or overdamped");
  }
  omega_g_ = gust.frequency_rad_s();
  omega_d_ = w * std::sqrt(1.0 - z * z);
  s_ = {-z * w, omega_d_};
  const cd d{w * w - omega_g_ * omega_g_, 2.0 * z * w * omega_g_};
  const double tg = gust.duration_s();

  std::vector<Contribution> c;
  c.push_back({0.0, 0.0, cd{entry.displacement, -(entry.velocity + z * w * entry.displacement) / omega_d_}});
  // a Im(e^{i phi} h(t - t0)) from t0 on.
  auto add = [&](double a, double phi, double t0) {
    const cd rot = std::polar(1.0, phi);
    const cd p = rot / d, q = rot * cd{z * w, omega_g_} / (omega_d_ * d);
    c.push_back({t0, a * rot * std::polar(1.0, -omega_g_ * t0) / d, -a * cd{p.imag(), -q.imag()}});
  };
  for (const auto& l : loads) {
    add(l.amplitude, 0.0, l.delay_s);
    add(-l.amplitude, omega_g_ * tg, l.delay_s + tg);
  }
  std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  // Coefficients from each event on; B is carried to the new event's time before adding.
  cd forced = 0.0, free = 0.0;
  double t_prev = 0.0;
  for (std::size_t i = 0; i < c.size();) {
    const double t = c[i].time_s;
    free *= std::exp(s_ * (t - t_prev));
    while (i < c.size() && c[i].time_s <= t + 1e-12) {
      forced += c[i].forced;
      free += c[i].free;
      ++i;
    }
    events_.push_back(t);
    forced_.push_back(forced);
    free_.push_back(free);
    t_prev = t;
  }
}

std::size_t SinusoidalGustResponse::interval_of(double t) const {
  const auto it = std::upper_bound(events_.begin(), events_.end(), t);
  return it == events_.begin() ? 0 : static_cast<std::size_t>(it - events_.begin()) - 1;
}

double SinusoidalGustResponse::evaluate(std::size_t k, double t, int order) const {
  const cd e_forced = forced_[k] * std::polar(1.0, omega_g_ * t);
  const cd e_free = free_[k] * std::exp(s_ * (t - events_[k]));
  switch (order) {
    case 0: return e_forced.imag() + e_free.real();
    case 1: return (cd{0.0, omega_g_} * e_forced).imag() + (s_ * e_free).real();
    default: return (-omega_g_ * omega_g_ * e_forced).imag() + (s_ * s_ * e_free).real();
  }
}

double SinusoidalGustResponse::displacement(double t) const { return t < 0.0 ? 0.0 : evaluate(interval_of(t), t, 0); }
double SinusoidalGustResponse::velocity(double t) const { return t < 0.0 ? 0.0 : evaluate(interval_of(t), t, 1); }

Extremum SinusoidalGustResponse::max_abs_displacement() const {
  const double period = 2.0 * std::numbers::pi / std::max(omega_g_, omega_d_);
  const double h_target = period / kSamplesPerPeriod;
  const double end = events_.back() + 2.0 * std::numbers::pi / omega_d_;
  Extremum best;
  auto consider = [&](double v, double t) {
    if (std::abs(v) > best.value) best = {std::abs(v), t};
  };
  for (std::size_t k = 0; k < events_.size(); ++k) {
    const double a = events_[k], b = k + 1 < events_.size() ? events_[k + 1] : end;
    if (b <= a) continue;
    const double steps = std::ceil((b - a) / h_target);
    // An int would wrap for a gust millions of periods long: say so instead.
    if (!(steps <= 1e9)) throw ParameterError("/wavelength_m", "the gust lasts more than 1e9 sampling steps of the mode");
    const int n = std::max(2, static_cast<int>(steps));
    const double h = (b - a) / n;
    // March with rotations instead of fresh exponentials.
    cd z_forced = forced_[k] * std::polar(1.0, omega_g_ * a), z_free = free_[k];
    const cd step_forced = std::polar(1.0, omega_g_ * h), step_free = std::exp(s_ * h);
    double prev2 = 0.0, prev = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double v = z_forced.imag() + z_free.real();
      if (i == 0 || i == n) consider(v, a + i * h);
      if (i >= 2 && std::abs(prev) >= std::abs(prev2) && std::abs(prev) >= std::abs(v)) {
        // A sampled peak of |q| at a + (i-1) h: Newton on q' = 0 from there.
        double t = a + (i - 1) * h;
        for (int it = 0; it < 4; ++it) {
          const double d1 = evaluate(k, t, 1), d2 = evaluate(k, t, 2);
          if (d2 == 0.0) break;
          const double next = t - d1 / d2;
          if (next < a || next > b || std::abs(next - (a + (i - 1) * h)) > h) break;
          t = next;
        }
        consider(evaluate(k, t, 0), t);
        consider(prev, a + (i - 1) * h);
      }
      prev2 = prev;
      prev = v;
      z_forced *= step_forced;
      z_free *= step_free;
    }
  }
  return best;
}

}  // namespace aeroresp::gust
