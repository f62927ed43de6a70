#include "core/frequency_domain/forcing_transform.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/dynamics/gust_entry_response.hpp"
#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::response {
namespace {

using Complex = std::complex<double>;

// Quadrature of the impulsive growth forces: nodes s_j and, per force row r, c(r, j) = w_j u_r(s_j).
struct ForcingQuadrature {
  std::vector<double> nodes;
  Eigen::MatrixXd weighted;  // (m - 1) x nodes: N, M, Q_1..Q_n
};

ForcingQuadrature forcing_quadrature(const dynamics::SecondOrderModel& model, const aero::GrowthFunctions& growth,
                                     aero::Representation rep, double max_frequency_hz,
                                     const ForcingTransformOptions& settings) {
  ForcingQuadrature quadrature;
  const auto rows = static_cast<Eigen::Index>(model.inputs.size()) - 1;
  if (rep == aero::Representation::InstantaneousImmersion) {
    quadrature.weighted = Eigen::MatrixXd::Zero(rows, 0);
    return quadrature;  // all delta
  }
  const double settle = growth.settle_time_s(rep, settings.tail_tolerance);
  std::vector<double> breaks{0.0, settle};
  const auto events = growth.events();
  for (double t : events.region_entry_s) breaks.push_back(t);
  for (double t : events.region_exit_s) breaks.push_back(t);
  if (rep == aero::Representation::PenetrationWithLiftGrowth) {
    // Graded panels after each onset: the growth varies on the scale M R/U there.
    for (const auto& onset : growth.growth_onsets()) {
      for (double k = 0.5; k <= 32.0; k *= 4.0) breaks.push_back(onset.time_s + k * onset.time_scale_s);
    }
  }
  std::erase_if(breaks, [&](double t) { return t < 0.0 || t > settle; });
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [](double a, double b) { return b - a < 1e-12; }),
               breaks.end());
  const double max_width = max_frequency_hz > 0.0 ? 1.0 / (settings.panels_per_period * max_frequency_hz) : settle;
  const auto& rule = numerics::gauss_legendre(8);
  std::vector<double> weights;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double lo = breaks[b], hi = breaks[b + 1];
    const int panels = std::max(1, static_cast<int>(std::ceil((hi - lo) / max_width)));
    for (int p = 0; p < panels; ++p) {
      const double a = lo + (hi - lo) * p / panels, c = lo + (hi - lo) * (p + 1) / panels;
      // Gauss nodes come in descending order; the growth series wants ascending times.
      for (std::size_t k = rule.nodes.size(); k-- > 0;) {
        quadrature.nodes.push_back(0.5 * (a + c) + 0.5 * (c - a) * rule.nodes[k]);
        weights.push_back(0.5 * (c - a) * rule.weights[k]);
      }
    }
  }
  const auto series = growth.series(rep, aero::WindInput::Impulse, quadrature.nodes);
  quadrature.weighted.resize(rows, static_cast<Eigen::Index>(quadrature.nodes.size()));
  for (std::size_t j = 0; j < quadrature.nodes.size(); ++j) {
    const auto c = static_cast<Eigen::Index>(j);
    quadrature.weighted(0, c) = weights[j] * series.normal_force[j];
    quadrature.weighted(1, c) = weights[j] * series.moment[j];
    for (std::size_t m = 0; m < series.modal.size(); ++m) quadrature.weighted(2 + static_cast<Eigen::Index>(m), c) = weights[j] * series.modal[m][j];
  }
  return quadrature;
}

Eigen::MatrixXcd with_deltas(const dynamics::SecondOrderModel& model, const aero::GrowthFunctions& growth,
                             aero::Representation rep, Eigen::MatrixXcd smooth_rows, Eigen::Index count) {
  const auto m = static_cast<Eigen::Index>(model.inputs.size());
  if (model.inputs.back() != "alpha_w" || m != static_cast<Eigen::Index>(growth.mode_count()) + 3) {
    throw std::invalid_argument("forcing transform: the model's inputs are not [N, M, Q_1..Q_n, alpha_w]");
  }
  const Eigen::VectorXd w0 = dynamics::input_delta_weights(model, growth, rep, aero::WindInput::Impulse);
  Eigen::MatrixXcd u(m, count);
  for (Eigen::Index k = 0; k < count; ++k) u.col(k) = w0.cast<Complex>();
  if (smooth_rows.size() > 0) u.topRows(m - 1) += smooth_rows;
  return u;
}

double max_of(std::span<const double> f) {
  double fmax = 0.0;
  for (double x : f) {
    if (!(x >= 0.0) || !std::isfinite(x)) throw std::invalid_argument("forcing transform: frequencies must be finite and >= 0");
    fmax = std::max(fmax, x);
  }
  return fmax;
}

}  // namespace

Eigen::MatrixXcd impulsive_forcing_transform_direct(const dynamics::SecondOrderModel& model,
                                                    const aero::GrowthFunctions& growth, aero::Representation rep,
                                                    std::span<const double> f_hz,
                                                    const ForcingTransformOptions& settings) {
  const auto count = static_cast<Eigen::Index>(f_hz.size());
  const auto q = forcing_quadrature(model, growth, rep, max_of(f_hz), settings);
  Eigen::MatrixXcd smooth = Eigen::MatrixXcd::Zero(q.weighted.rows(), q.nodes.empty() ? 0 : count);
  for (Eigen::Index k = 0; k < smooth.cols(); ++k) {
    const double omega = 2.0 * std::numbers::pi * f_hz[k];
    for (std::size_t j = 0; j < q.nodes.size(); ++j) {
      smooth.col(k) += q.weighted.col(static_cast<Eigen::Index>(j)).cast<Complex>() * std::polar(1.0, -omega * q.nodes[j]);
    }
  }
  return with_deltas(model, growth, rep, std::move(smooth), count);
}

Eigen::MatrixXcd impulsive_forcing_transform(const dynamics::SecondOrderModel& model,
                                             const aero::GrowthFunctions& growth, aero::Representation rep,
                                             std::span<const double> f_hz, const ForcingTransformOptions& settings) {
  const auto count = static_cast<Eigen::Index>(f_hz.size());
  const double fmax = max_of(f_hz);
  if (rep == aero::Representation::InstantaneousImmersion) return with_deltas(model, growth, rep, {}, count);
  const double settle = growth.settle_time_s(rep, settings.tail_tolerance);
  const double df = 1.0 / (settings.auxiliary_points_per_hz_s * settle);
  const auto aux = static_cast<Eigen::Index>(std::ceil(fmax / df)) + 8;
  if (static_cast<double>(count) * 8.0 < static_cast<double>(aux)) {  // a few frequencies: sum directly
    return impulsive_forcing_transform_direct(model, growth, rep, f_hz, settings);
  }
  const auto q = forcing_quadrature(model, growth, rep, fmax, settings);
  const auto rows = q.weighted.rows();
  // A(r, k) = sum_j c(r, j) exp(-i 2 pi k df s_j), phases advanced by one multiplication per step.
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(rows, aux);
  for (std::size_t j = 0; j < q.nodes.size(); ++j) {
    const Complex step = std::polar(1.0, -2.0 * std::numbers::pi * df * q.nodes[j]);
    const Eigen::VectorXd c = q.weighted.col(static_cast<Eigen::Index>(j));
    Complex phase = 1.0;
    for (Eigen::Index k = 0; k < aux; ++k) {
      for (Eigen::Index r = 0; r < rows; ++r) a(r, k) += c[r] * phase;
      phase *= step;
    }
  }
  // 8-point Lagrange interpolation, the point in the middle interval of its stencil.
  constexpr int kStencil = 8;
  Eigen::MatrixXcd smooth(rows, count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const double x = f_hz[k] / df;
    const auto k0 = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor(x)) - kStencil / 2 + 1, 0, aux - kStencil);
    const double t = x - static_cast<double>(k0);  // stencil nodes at 0 .. 7
    smooth.col(k).setZero();
    for (int i = 0; i < kStencil; ++i) {
      double l = 1.0;
      for (int j = 0; j < kStencil; ++j) {
        if (j != i) l *= (t - j) / static_cast<double>(i - j);
      }
      smooth.col(k) += l * a.col(k0 + i);
    }
  }
  return with_deltas(model, growth, rep, std::move(smooth), count);
}

}  // namespace aeroresp::response
