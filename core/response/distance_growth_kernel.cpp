#include "core/response/distance_growth_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::response {
namespace {

Eigen::VectorXd forces_vector_of(const aero::GeneralizedForces& f) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(2 + f.modal.size()));
  v[0] = f.normal_force;
  v[1] = f.moment;
  for (std::size_t m = 0; m < f.modal.size(); ++m) v[2 + static_cast<Eigen::Index>(m)] = f.modal[m];
  return v;
}

void series_into(const aero::GrowthSeries& s, Eigen::MatrixXd& out, double scale) {
  const auto count = static_cast<Eigen::Index>(s.normal_force.size());
  out.resize(static_cast<Eigen::Index>(2 + s.modal.size()), count);
  for (Eigen::Index k = 0; k < count; ++k) {
    out(0, k) = scale * s.normal_force[static_cast<std::size_t>(k)];
    out(1, k) = scale * s.moment[static_cast<std::size_t>(k)];
    for (std::size_t m = 0; m < s.modal.size(); ++m) {
      out(2 + static_cast<Eigen::Index>(m), k) = scale * s.modal[m][static_cast<std::size_t>(k)];
    }
  }
}

// The kernel's breaks in sigma: 0, the reach, every penetration event and lift-growth onset.
std::vector<double> kernel_breaks(const aero::GrowthFunctions& growth,
                                  const std::vector<aero::GrowthFunctions::GrowthOnset>& onsets, double u,
                                  double reach_m) {
  std::vector<double> breaks{0.0, reach_m};
  const auto events = growth.events();
  for (double t : events.region_entry_s) breaks.push_back(u * t);
  for (double t : events.region_exit_s) breaks.push_back(u * t);
  for (const auto& o : onsets) breaks.push_back(u * o.time_s);
  std::erase_if(breaks, [&](double b) { return b < 0.0 || b > reach_m; });
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-9; }), breaks.end());
  return breaks;
}

// Nodes: every break exactly, 2 m apart otherwise, a quarter of the local growth scale M R for
// 40 scales after each onset (where f0 changes fastest).
std::vector<double> kernel_nodes(const std::vector<double>& breaks,
                                 const std::vector<aero::GrowthFunctions::GrowthOnset>& onsets, double u) {
  // 2 m: f0's exponential tail has a scale M R of 2-14 m on the catalog body, which cubic
  // Hermite follows to a few parts in 1e6 of the force at this spacing.
  constexpr double kBaseSpacingM = 2.0;
  std::vector<double> sigma;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    double x = breaks[b];
    while (x < breaks[b + 1] - 1e-9) {
      sigma.push_back(x);
      double h = kBaseSpacingM;
      for (const auto& o : onsets) {
        const double at = u * o.time_s, scale = u * o.time_scale_s;
        if (x >= at - 1e-9 && x < at + 40.0 * scale) h = std::min(h, 0.25 * scale);
      }
      x = std::min(x + h, breaks[b + 1]);
    }
  }
  sigma.push_back(breaks.back());
  return sigma;
}

// The times tau = sigma / U of the nodes.
std::vector<double> kernel_node_times(const std::vector<double>& sigma, double u) {
  std::vector<double> tau(sigma.size());
  for (std::size_t j = 0; j < sigma.size(); ++j) tau[j] = sigma[j] / u;
  return tau;
}

// The times of the Gauss-Legendre nodes of each interval between the kernel's nodes, ascending
// within each interval (so all of them ascend).
std::vector<double> kernel_gauss_times(const std::vector<double>& sigma, double u, const numerics::GaussLegendreRule& rule) {
  std::vector<double> gauss_tau;
  gauss_tau.reserve(8 * sigma.size());
  std::vector<double> local;
  for (std::size_t j = 0; j + 1 < sigma.size(); ++j) {
    const double a = sigma[j], b = sigma[j + 1];
    local.clear();
    for (double node : rule.nodes) local.push_back((0.5 * (a + b) + 0.5 * (b - a) * node) / u);
    std::sort(local.begin(), local.end());
    gauss_tau.insert(gauss_tau.end(), local.begin(), local.end());
  }
  return gauss_tau;
}

// The rule's weights in the order the sorted nodes took (the rule is symmetric, so the same
// multiset; sort the pairs to be exact).
std::vector<double> weights_of_sorted_nodes(const numerics::GaussLegendreRule& rule) {
  std::vector<double> sorted_weights(rule.weights.begin(), rule.weights.end());
  std::vector<std::pair<double, double>> pairs;
  for (std::size_t q = 0; q < rule.nodes.size(); ++q) pairs.emplace_back(rule.nodes[q], rule.weights[q]);
  std::sort(pairs.begin(), pairs.end());
  for (std::size_t q = 0; q < pairs.size(); ++q) sorted_weights[q] = pairs[q].second;
  return sorted_weights;
}

// S1 = sigma K1 - int_0^sigma K1 at the nodes, the integral accumulated by 8-point
// Gauss-Legendre on each interval from K1 at its Gauss nodes (K1 is smooth between nodes:
// the events are nodes).
Eigen::MatrixXd step_first_moments(const std::vector<double>& sigma, const Eigen::MatrixXd& k1,
                                   const Eigen::MatrixXd& at_gauss, const std::vector<double>& sorted_weights) {
  const auto n = k1.rows();
  Eigen::MatrixXd s1 = Eigen::MatrixXd::Zero(n, k1.cols());
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(n);
  for (std::size_t j = 0; j + 1 < sigma.size(); ++j) {
    const double half = 0.5 * (sigma[j + 1] - sigma[j]);
    for (std::size_t q = 0; q < sorted_weights.size(); ++q) {
      integral += half * sorted_weights[q] * at_gauss.col(static_cast<Eigen::Index>(8 * j + q));
    }
    const auto c = static_cast<Eigen::Index>(j + 1);
    s1.col(c) = sigma[j + 1] * k1.col(c) - integral;
  }
  return s1;
}

// K2 = sigma K1 - S1 on each node interval, with K1 and S1 the cubic Hermite interpolants of
// their node values and slopes (K and sigma K): a quartic in t = (sigma - a) / (b - a), laid
// out as DistanceGrowthKernel::ramp_ describes. With sigma = a + h t and the Hermite cubics
// K1 = sum c_k t^k, S1 = sum d_k t^k, K2's coefficients are a c_k + h c_k-1 - d_k.
std::vector<double> ramp_coefficients(const std::vector<double>& sigma, const Eigen::MatrixXd& k1,
                                      const Eigen::MatrixXd& s1, const Eigen::MatrixXd& k_right,
                                      const Eigen::MatrixXd& k_left) {
  const auto nf = static_cast<std::size_t>(k1.rows());
  std::vector<double> ramp(5 * nf * (sigma.size() - 1));
  for (std::size_t j = 0; j + 1 < sigma.size(); ++j) {
    const auto ja = static_cast<Eigen::Index>(j), jb = ja + 1;
    const double a = sigma[j], b = sigma[j + 1], h = b - a;
    for (std::size_t f = 0; f < nf; ++f) {
      const auto r = static_cast<Eigen::Index>(f);
      const double k1a = k1(r, ja), k1b = k1(r, jb), ka = h * k_right(r, ja), kb = h * k_left(r, jb);
      const double s1a = s1(r, ja), s1b = s1(r, jb), sa = a * ka, sb = b * kb;
      // Cubic Hermite in t: p(t) = pa + pa' t + (3 (pb - pa) - 2 pa' - pb') t^2 + (2 (pa - pb) + pa' + pb') t^3.
      const double c[4] = {k1a, ka, 3.0 * (k1b - k1a) - 2.0 * ka - kb, 2.0 * (k1a - k1b) + ka + kb};
      const double d[4] = {s1a, sa, 3.0 * (s1b - s1a) - 2.0 * sa - sb, 2.0 * (s1a - s1b) + sa + sb};
      double* out = &ramp[5 * nf * j + f];
      out[0] = a * c[0] - d[0];
      for (std::size_t k = 1; k < 4; ++k) out[k * nf] = a * c[k] + h * c[k - 1] - d[k];
      out[4 * nf] = h * c[3];
    }
  }
  return ramp;
}

}  // namespace

DistanceGrowthKernel::DistanceGrowthKernel(const aero::GrowthFunctions& growth, aero::Representation rep,
                                           double tolerance) {
  steady_ = forces_vector_of(growth.steady_state());
  immersion_ = rep == aero::Representation::InstantaneousImmersion;
  if (immersion_) return;
  const double u = growth.flow().velocity_mps;
  reach_m_ = u * growth.settle_time_s(rep, tolerance);

  std::vector<aero::GrowthFunctions::GrowthOnset> onsets;
  if (rep == aero::Representation::PenetrationWithLiftGrowth) onsets = growth.growth_onsets();
  sigma_ = kernel_nodes(kernel_breaks(growth, onsets, u, reach_m_), onsets, u);

  // K1 = N_s(sigma/U) at the nodes; K = N_i(sigma/U)/U on each side of them; K1 at the
  // 8-point Gauss-Legendre nodes of each interval (for S1 below): one pass of the growth
  // functions over all of them.
  const std::vector<double> tau = kernel_node_times(sigma_, u);
  const auto& rule = numerics::gauss_legendre(8);
  const std::vector<double> gauss_tau = kernel_gauss_times(sigma_, u, rule);
  const auto tables = growth.kernel_tables(rep, tau, gauss_tau, rule.nodes.size());
  series_into(tables.step_at_nodes, k1_, 1.0);
  series_into(tables.impulse_below, k_left_, 1.0 / u);
  series_into(tables.impulse_above, k_right_, 1.0 / u);
  k_left_.col(0) = k_right_.col(0);

  Eigen::MatrixXd at_gauss;
  series_into(tables.step_at_interior, at_gauss, 1.0);
  const Eigen::MatrixXd s1 = step_first_moments(sigma_, k1_, at_gauss, weights_of_sorted_nodes(rule));
  ramp_ = ramp_coefficients(sigma_, k1_, s1, k_right_, k_left_);
  k1_end_ = k1_.col(k1_.cols() - 1);
  s1_end_ = s1.col(s1.cols() - 1);
}

inline std::size_t DistanceGrowthKernel::interval_of(double sigma, std::size_t& hint) const {
  std::size_t lower;
  if (hint + 1 < sigma_.size()) {
    lower = hint;
    while (lower + 2 < sigma_.size() && sigma_[lower + 1] <= sigma) ++lower;
    while (lower > 0 && sigma_[lower] > sigma) --lower;
  } else {
    lower = static_cast<std::size_t>(std::upper_bound(sigma_.begin(), sigma_.end(), sigma) - sigma_.begin()) - 1;
  }
  hint = lower;
  return lower;
}

void DistanceGrowthKernel::step_at(double sigma, double* __restrict k1, std::size_t& hint) const {
  const auto nf = k1_.rows();
  if (sigma <= 0.0) {
    for (Eigen::Index f = 0; f < nf; ++f) k1[f] = 0.0;
    return;
  }
  if (sigma >= sigma_.back()) {
    for (Eigen::Index f = 0; f < nf; ++f) k1[f] = k1_end_[f];
    return;
  }
  const std::size_t lower = interval_of(sigma, hint);
  const auto j0 = static_cast<Eigen::Index>(lower);
  const auto j1 = j0 + 1;
  const double a = sigma_[lower], h = sigma_[lower + 1] - a;
  const double t = (sigma - a) / h, t2 = t * t, t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = (t3 - 2.0 * t2 + t) * h, h01 = 3.0 * t2 - 2.0 * t3,
               h11 = (t3 - t2) * h;
  for (Eigen::Index f = 0; f < nf; ++f) {
    k1[f] = h00 * k1_(f, j0) + h10 * k_right_(f, j0) + h01 * k1_(f, j1) + h11 * k_left_(f, j1);
  }
}

inline void DistanceGrowthKernel::add_ramp_at(double sigma, double weight, double* __restrict sum, std::size_t& hint) const {
  const auto nf = static_cast<std::size_t>(k1_.rows());
  if (sigma <= 0.0) return;
  if (sigma >= sigma_.back()) {
    for (std::size_t f = 0; f < nf; ++f) sum[f] += weight * (sigma * k1_end_[static_cast<Eigen::Index>(f)] - s1_end_[static_cast<Eigen::Index>(f)]);
    return;
  }
  const std::size_t lower = interval_of(sigma, hint);
  const double a = sigma_[lower];
  const double t = (sigma - a) / (sigma_[lower + 1] - a);
  const double* __restrict c = &ramp_[5 * nf * lower];
  for (std::size_t f = 0; f < nf; ++f) {
    sum[f] += weight * ((((c[4 * nf + f] * t + c[3 * nf + f]) * t + c[2 * nf + f]) * t + c[nf + f]) * t + c[f]);
  }
}

void DistanceGrowthKernel::forces(const wind::WindProfile& wind, double start_m, double s, Eigen::Ref<Eigen::VectorXd> out,
                                  SearchHints* hints) const {
  out.setZero();
  if (s < start_m) return;
  if (s > wind.max_altitude_m() + 1e-9 * std::max(1.0, std::abs(wind.max_altitude_m()))) {
    throw std::out_of_range("the wind table ends below the vehicle's altitude");
  }
  if (immersion_) {
    out = steady_ * wind.at(std::min(s, wind.max_altitude_m()));
    return;
  }
  const auto& alt = wind.altitudes_m();
  const auto& w = wind.winds_mps();
  const double lowest = std::max(start_m, s - reach_m_);
  if (lowest < alt.front()) throw std::out_of_range("the wind table starts above the record's start");
  const auto nf = k1_.rows();
  constexpr Eigen::Index kMaxForces = 64;
  if (nf > kMaxForces) throw std::invalid_argument("distance growth kernel: more than 62 modes");
  double* result = out.data();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(alt.begin(), alt.end(), lowest) - alt.begin());
  i = i == 0 ? 0 : i - 1;
  if (i + 1 >= alt.size() || !(lowest < s)) return;  // nothing of the table within reach below s
  // Without hints, one walking hint: the nodes are met at decreasing sigma.
  std::size_t walking = sigma_.size();
  if (hints != nullptr && hints->interval.size() != alt.size() + 1) hints->interval.assign(alt.size() + 1, sigma_.size());
  const auto hint_of = [&](std::size_t slot) -> std::size_t& { return hints != nullptr ? hints->interval[slot] : walking; };
  const auto slope = [&](std::size_t k) { return (w[k + 1] - w[k]) / (alt[k + 1] - alt[k]); };
  // The wind's value and slope at the lowest altitude reached: a step and a ramp from there.
  double g = slope(i);
  double k1[kMaxForces];
  step_at(s - lowest, k1, hint_of(alt.size()));
  const double w_lowest = w[i] + g * (lowest - alt[i]);
  for (Eigen::Index f = 0; f < nf; ++f) result[f] = w_lowest * k1[f];
  add_ramp_at(s - lowest, g, result, hint_of(alt.size()));
  // A ramp from every node above it and below s with the change of slope there; the wind ends
  // at the table's top (s may lie above it by rounding): there it steps down to zero.
  for (std::size_t node = i + 1; node < alt.size() && alt[node] < s; ++node) {
    std::size_t& hint = hint_of(node);
    if (node + 1 < alt.size()) {
      const double g_above = slope(node);
      add_ramp_at(s - alt[node], g_above - g, result, hint);
      g = g_above;
    } else {
      step_at(s - alt[node], k1, hint);
      for (Eigen::Index f = 0; f < nf; ++f) result[f] -= w[node] * k1[f];
      add_ramp_at(s - alt[node], -g, result, hint);
    }
  }
}

}  // namespace aeroresp::response
