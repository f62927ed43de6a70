#include "core/gust/coupled_gust_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace aeroresp::gust {
namespace {

using cd = std::complex<double>;

struct Grid {
  double h = 0.0;
  std::size_t samples = 0;     // t = 0 .. (samples - 1) h
  std::size_t gust_steps = 0;  // T_g / h
};

Grid record_grid(const SinusoidalGust& gust, const CoupledSweepOptions& s) {
  const double tg = gust.duration_s();
  const double period = gust.wavelength_m / gust.velocity_mps;
  const double h_max = std::min(s.max_step_s, period / 40.0);
  Grid g;
  g.gust_steps = static_cast<std::size_t>(std::ceil(tg / h_max - 1e-9));
  g.h = tg / static_cast<double>(g.gust_steps);
  g.samples = static_cast<std::size_t>(std::ceil((tg + s.tail_s) / g.h - 1e-9)) + 1;
  return g;
}

// Uniform samples of displacement `i` of a trajectory by cubic Hermite (values and rates).
std::vector<double> resample(const dynamics::Trajectory& tr, Eigen::Index n, Eigen::Index i, double h,
                             std::size_t samples) {
  std::vector<double> out(samples);
  const auto& t = tr.time_s;
  std::size_t k = 0;
  for (std::size_t j = 0; j < samples; ++j) {
    const double s = static_cast<double>(j) * h;
    while (k + 2 < t.size() && t[k + 1] < s) ++k;
    const double dt = t[k + 1] - t[k];
    const double u = std::clamp((s - t[k]) / dt, 0.0, 1.0);
    const auto c0 = static_cast<Eigen::Index>(k), c1 = c0 + 1;
    out[j] = (1 + 2 * u) * (1 - u) * (1 - u) * tr.states(i, c0) + u * (1 - u) * (1 - u) * dt * tr.states(n + i, c0) +
             u * u * (3 - 2 * u) * tr.states(i, c1) + u * u * (u - 1) * dt * tr.states(n + i, c1);
  }
  return out;
}

// Filon weights of one step: int_0^h (R_j (1 - tau/h) + R_j+1 tau/h) e^{-i w tau} d tau = R_j w0 + R_j+1 w1.
void filon_weights(double w, double h, cd& w0, cd& w1) {
  const double x = w * h;
  cd i0, i1;  // int_0^h e^{-i w tau} and int_0^h tau e^{-i w tau}
  if (std::abs(x) < 1e-3) {
    i0 = h * cd{1.0 - x * x / 6.0, -x / 2.0 + x * x * x / 24.0};
    i1 = h * h * cd{0.5 - x * x / 8.0, -x / 3.0};
  } else {
    const cd e = std::polar(1.0, -x), iw{0.0, w};
    i0 = (1.0 - e) / iw;
    i1 = -h * e / iw + (e - 1.0) / (w * w);
  }
  w1 = i1 / h;
  w0 = i0 - w1;
}

void check_trajectory_grid(const dynamics::Trajectory& tr, Eigen::Index n, Eigen::Index i, const Grid& g) {
  if (i < 0 || i >= n || tr.states.rows() < 2 * n) throw std::invalid_argument("coupled sweep: coordinate index out of range");
  if (tr.time_s.size() < 2 || tr.time_s.back() < static_cast<double>(g.samples - 1) * g.h - 1e-9) {
    throw std::invalid_argument("coupled sweep: impulsive responses cover " + std::to_string(tr.time_s.back()) +
                                " s, the record needs " + std::to_string(static_cast<double>(g.samples - 1) * g.h) + " s");
  }
}

// R(t_k) = dW Im(e^{i w t_k} [C_k - C_{k-m}]) on the grid.
// `feedthrough` d adds d W(t) itself. With `rate`, the kernel is convolved with W'(t) =
// dW omega cos(omega t) instead (an acceleration by parts, response/output_kernel.hpp: W(0) = 0,
// so the boundary term vanishes).
template <typename Sink>
void convolve(const std::vector<double>& kernel, const SinusoidalGust& gust, const Grid& g, Sink&& sink,
              double feedthrough = 0.0, bool rate = false) {
  const double w = gust.frequency_rad_s();
  cd w0, w1;
  filon_weights(w, g.h, w0, w1);
  std::vector<cd> c(g.samples);
  const cd step = std::polar(1.0, -w * g.h);
  cd rot = 1.0;  // e^{-i w t_j}
  c[0] = 0.0;
  for (std::size_t j = 0; j + 1 < g.samples; ++j) {
    c[j + 1] = c[j] + rot * (kernel[j] * w0 + kernel[j + 1] * w1);
    rot *= step;
  }
  cd forward = 1.0;  // e^{i w t_k}
  const cd step_forward = std::conj(step);
  for (std::size_t k = 0; k < g.samples; ++k) {
    const cd window = k >= g.gust_steps ? c[k] - c[k - g.gust_steps] : c[k];
    const cd turned = forward * window;
    double r = rate ? gust.amplitude_mps * w * turned.real() : gust.amplitude_mps * turned.imag();
    if (feedthrough != 0.0 && k <= g.gust_steps) r += feedthrough * gust.amplitude_mps * forward.imag();
    sink(k, r);
    forward *= step_forward;
  }
}

Extremum largest_response(const std::vector<double>& kernel, double feedthrough, const std::vector<double>& added,
                          const SinusoidalGust& gust, const Grid& g);

}  // namespace

double coupled_record_s(const SinusoidalGust& gust, const CoupledSweepOptions& settings) {
  const Grid g = record_grid(gust, settings);
  return static_cast<double>(g.samples - 1) * g.h;
}

std::vector<Extremum> coupled_sinusoid_maxima(const dynamics::Trajectory& impulse, Eigen::Index n,
                                              const std::vector<Eigen::Index>& indices, const SinusoidalGust& gust,
                                              const CoupledSweepOptions& settings) {
  validate(gust);
  const Grid g = record_grid(gust, settings);
  std::vector<Extremum> out;
  out.reserve(indices.size());
  for (const Eigen::Index i : indices) {
    check_trajectory_grid(impulse, n, i, g);
    out.push_back(largest_response(resample(impulse, n, i, g.h, g.samples), 0.0, {}, gust, g));
  }
  return out;
}

std::vector<Extremum> coupled_sinusoid_maxima(const dynamics::GustEntryResponse& impulse,
                                              const std::vector<response::OutputCoordinate>& outputs,
                                              const SinusoidalGust& gust, const CoupledSweepOptions& settings) {
  validate(gust);
  const Grid g = record_grid(gust, settings);
  const Eigen::Index n = impulse.trajectory.states.rows() / 2;
  check_trajectory_grid(impulse.trajectory, n, 0, g);
  std::vector<response::OutputKernelTable> kernels;
  kernels.reserve(outputs.size());
  for (const auto& output : outputs) kernels.push_back(response::output_kernel_table(impulse, output));
  return coupled_sinusoid_maxima(kernels, gust, settings);
}

std::vector<Extremum> coupled_sinusoid_maxima(const std::vector<response::OutputKernelTable>& kernels,
                                              const SinusoidalGust& gust, const CoupledSweepOptions& settings) {
  validate(gust);
  const Grid g = record_grid(gust, settings);
  const double needed_s = static_cast<double>(g.samples - 1) * g.h;
  std::vector<Extremum> out;
  out.reserve(kernels.size());
  response::SampledKernel kernel;
  for (const auto& table : kernels) {
    if (table.time_s.size() < 2 || table.time_s.back() < needed_s - 1e-9) {
      throw std::invalid_argument("coupled sweep: impulsive responses cover " +
                                  std::to_string(table.time_s.empty() ? 0.0 : table.time_s.back()) +
                                  " s, the record needs " + std::to_string(needed_s) + " s");
    }
    response::sample_output_kernel(table, g.h, g.samples, kernel);
    std::vector<double> by_parts;
    if (!kernel.rate_samples.empty()) {
      by_parts.resize(g.samples);
      convolve(kernel.rate_samples, gust, g, [&](std::size_t k, double v) { by_parts[k] = v; }, 0.0, true);
    }
    out.push_back(largest_response(kernel.samples, kernel.feedthrough, by_parts, gust, g));
  }
  return out;
}

namespace {

// max_t |R(t)| of the kernel's response (plus `added`, sample by sample, when not empty).
Extremum largest_response(const std::vector<double>& kernel, double feedthrough, const std::vector<double>& added,
                          const SinusoidalGust& gust, const Grid& g) {
  // Largest sample, then the vertex of the parabola through it and its neighbours.
  double prev2 = 0.0, prev = 0.0;
  Extremum best;
  convolve(kernel, gust, g, [&](std::size_t k, double v) {
      if (!added.empty()) v += added[k];
      if (k >= 2 && std::abs(prev) >= std::abs(prev2) && std::abs(prev) >= std::abs(v) && std::abs(prev) > 0.0) {
        const double curvature = prev2 - 2.0 * prev + v;
        double offset = 0.0, peak = prev;
        if (curvature != 0.0) {
          offset = std::clamp(0.5 * (prev2 - v) / curvature, -1.0, 1.0);
          peak = prev - 0.25 * (prev2 - v) * offset;
        }
        if (std::abs(peak) > best.value) best = {std::abs(peak), (static_cast<double>(k) - 1.0 + offset) * g.h};
      }
      if (std::abs(v) > best.value && (k + 1 == g.samples)) best = {std::abs(v), static_cast<double>(k) * g.h};
      prev2 = prev;
      prev = v;
    }, feedthrough);
  return best;
}

}  // namespace

CoupledHistory coupled_sinusoid_response(const dynamics::Trajectory& impulse, Eigen::Index n, Eigen::Index index,
                                         const SinusoidalGust& gust, const CoupledSweepOptions& settings) {
  validate(gust);
  const Grid g = record_grid(gust, settings);
  check_trajectory_grid(impulse, n, index, g);
  const auto kernel = resample(impulse, n, index, g.h, g.samples);
  CoupledHistory h;
  h.step_s = g.h;
  h.response.resize(g.samples);
  convolve(kernel, gust, g, [&](std::size_t k, double v) { h.response[k] = v; });
  return h;
}

}  // namespace aeroresp::gust
