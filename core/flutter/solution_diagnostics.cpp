#include "core/flutter/solution_diagnostics.hpp"

#include <algorithm>
#include <cmath>

#include "core/flutter/assumed_modes.hpp"

namespace aeroresp::flutter {

std::vector<double> k_method_reduced_frequencies(const FlutterModel& model, const SpeedRange& range) {
  const Eigen::VectorXd natural = natural_frequencies_rad_s(model.mass, model.stiffness);
  const double omega_max = natural.maxCoeff();
  double omega_min = omega_max;
  for (int i = 0; i < natural.size(); ++i) {
    if (natural(i) > 1e-6 * omega_max) omega_min = std::min(omega_min, natural(i));
  }
  const double b = model.reference_semichord_m;
  const double k_high = 1.5 * omega_max * b / range.from, k_low = 0.25 * omega_min * b / range.to;
  const int n = static_cast<int>(std::clamp(2 * range.count, 50LL, 4000LL));
  std::vector<double> ks(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ks[i] = k_high * std::pow(k_low / k_high, static_cast<double>(i) / (n - 1));
  return ks;
}

std::pair<double, double> pk_reduced_frequency_span(const FlutterModel& model, const SpeedRange& range, double k_cap) {
  const Eigen::VectorXd natural = natural_frequencies_rad_s(model.mass, model.stiffness);
  const double b = model.reference_semichord_m, top = natural.maxCoeff();
  double low = top;
  for (int i = 0; i < natural.size(); ++i) {
    if (natural(i) > 1e-6 * top) low = std::min(low, natural(i));
  }
  return {0.1 * low * b / range.to, std::min(2.0 * top * b / range.from, k_cap)};
}

PkDiagnostics diagnose_pk(const FlutterSolution& solution) {
  PkDiagnostics out;
  const auto& branches = solution.branches;
  for (std::size_t i = 0; i < branches.size(); ++i) {
    for (std::size_t j = i + 1; j < branches.size(); ++j) {
      const std::size_t n = std::min(branches[i].points.size(), branches[j].points.size());
      for (std::size_t p = 0; p < n; ++p) {
        const FlutterPoint& a = branches[i].points[p];
        const FlutterPoint& b = branches[j].points[p];
        if (std::abs(a.frequency_rad_s - b.frequency_rad_s) <= 1e-9 * std::abs(a.frequency_rad_s) &&
            std::abs(a.damping_g - b.damping_g) <= 1e-9 * std::max(1.0, std::abs(a.damping_g))) {
          out.collapsed.push_back({branches[i].mode, branches[j].mode, a.speed_mps});
          break;
        }
      }
    }
  }
  for (const FlutterBranch& branch : branches) {
    for (const FlutterPoint& point : branch.points) out.unconverged_points += point.converged ? 0 : 1;
  }
  return out;
}

}  // namespace aeroresp::flutter
