#include "core/response/distance_growth_kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/dynamics/gust_entry_response.hpp"
#include "core/numerics/gauss_legendre.hpp"
#include "tests/support/catalog_fixtures.hpp"

namespace aeroresp::response {
namespace {

using aero::Representation;

aero::GrowthFunctions growth_at_70s() {
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  return dynamics::band_growth_functions(v, *v.band_at(70.0));
}

// A wind table on 25 m nodes from 0 to 6 km: `shape` of the altitude.
template <typename Shape>
wind::WindProfile wind_of(Shape shape) {
  std::vector<double> alt, w;
  for (double a = 0.0; a <= 6000.0 + 1e-9; a += 25.0) {
    alt.push_back(a);
    w.push_back(shape(a));
  }
  return wind::WindProfile(alt, w);
}

// Every force's largest step value over the kernel's reach: the scale of its tolerance. The
// tables' cubic Hermite interpolation between nodes is good to about 4e-8 of it for N and M and
// 7e-6 for the modal forces (whose mode shapes bend within a node interval); the tests allow 3e-5.
std::vector<double> step_force_scales(const aero::GrowthFunctions& growth, Representation rep, double reach_m) {
  std::vector<double> times;
  for (double s = 0.0; s <= reach_m; s += 0.5) times.push_back(s / growth.flow().velocity_mps);
  const auto series = growth.series(rep, aero::WindInput::Step, times);
  std::vector<double> scale(2 + growth.mode_count(), 0.0);
  for (std::size_t k = 0; k < times.size(); ++k) {
    scale[0] = std::max(scale[0], std::abs(series.normal_force[k]));
    scale[1] = std::max(scale[1], std::abs(series.moment[k]));
    for (std::size_t m = 0; m < growth.mode_count(); ++m) scale[2 + m] = std::max(scale[2 + m], std::abs(series.modal[m][k]));
  }
  return scale;
}

double force_of(const aero::GrowthSeries& s, std::size_t f, std::size_t k) {
  return f == 0 ? s.normal_force[k] : f == 1 ? s.moment[k] : s.modal[f - 2][k];
}

// u(s) = W(b) K1(s - b) + int_b^s K1(s - y) W'(y) dy (K's convolution with the wind, by parts
// once, b the lowest altitude the kernel reaches): the step growth functions at 4-point
// Gauss-Legendre nodes of panels of at most 0.5 m, split where K1 or W' has a corner.
Eigen::VectorXd forces_by_quadrature(const aero::GrowthFunctions& growth, Representation rep, const wind::WindProfile& wind,
                                     double start_m, double reach_m, double s) {
  const double u = growth.flow().velocity_mps;
  const double bottom = std::max(start_m, s - reach_m);
  std::vector<double> corners{0.0, s - bottom};
  const auto events = growth.events();
  for (double t : events.region_entry_s) corners.push_back(u * t);
  for (double t : events.region_exit_s) corners.push_back(u * t);
  for (const auto& o : growth.growth_onsets()) corners.push_back(u * o.time_s);
  for (double a : wind.altitudes_m()) corners.push_back(s - a);
  std::erase_if(corners, [&](double c) { return c < 0.0 || c > s - bottom; });
  std::sort(corners.begin(), corners.end());
  const auto& rule = numerics::gauss_legendre(4);
  std::vector<double> sigma, weight;
  for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
    const double a = corners[c], b = corners[c + 1];
    if (b - a < 1e-12) continue;
    const int panels = static_cast<int>(std::ceil((b - a) / 0.5));
    const double width = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
      std::vector<std::pair<double, double>> nodes;
      for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
        nodes.emplace_back(a + width * (p + 0.5 + 0.5 * rule.nodes[q]), 0.5 * width * rule.weights[q]);
      }
      std::sort(nodes.begin(), nodes.end());
      for (const auto& [x, wq] : nodes) {
        sigma.push_back(x);
        weight.push_back(wq);
      }
    }
  }
  std::vector<double> tau(sigma.size());
  for (std::size_t k = 0; k < sigma.size(); ++k) tau[k] = sigma[k] / u;
  const auto k1 = growth.series(rep, aero::WindInput::Step, tau);
  const auto k1_bottom = growth.series(rep, aero::WindInput::Step, std::vector<double>{(s - bottom) / u});
  const double eps = 1e-7;
  const auto slope_at = [&](double y) { return (wind.at(y + eps) - wind.at(y - eps)) / (2.0 * eps); };
  Eigen::VectorXd out(static_cast<Eigen::Index>(2 + growth.mode_count()));
  for (std::size_t f = 0; f < static_cast<std::size_t>(out.size()); ++f) {
    double sum = wind.at(bottom) * force_of(k1_bottom, f, 0);
    for (std::size_t k = 0; k < sigma.size(); ++k) sum += weight[k] * force_of(k1, f, k) * slope_at(s - sigma[k]);
    out[static_cast<Eigen::Index>(f)] = sum;
  }
  return out;
}

// A constant wind switched on at the record's start: the step growth functions of the
// distance flown since, times the wind (CR-326 §III.B, the growth functions' definition).
TEST(DistanceGrowthKernel, AConstantWindGivesTheStepGrowthFunctionsOfTheDistanceFlown) {
  const auto growth = growth_at_70s();
  const double u = growth.flow().velocity_mps;
  const auto wind = wind_of([](double) { return 10.0; });
  const double start = 1000.0;
  for (const Representation rep : {Representation::PurePenetration, Representation::PenetrationWithLiftGrowth}) {
    const DistanceGrowthKernel kernel(growth, rep);
    const auto scale = step_force_scales(growth, rep, kernel.reach_m());
    Eigen::VectorXd forces(static_cast<Eigen::Index>(kernel.force_count()));
    for (const double sigma : {0.3, 7.77, 31.4, 96.0, 211.3, 0.5 * kernel.reach_m(), kernel.reach_m() + 40.0}) {
      kernel.forces(wind, start, start + sigma, forces);
      const auto expected = growth.at(rep, aero::WindInput::Step, std::min(sigma, kernel.reach_m()) / u);
      EXPECT_NEAR(forces[0], 10.0 * expected.normal_force, 3e-5 * 10.0 * scale[0]) << sigma;
      EXPECT_NEAR(forces[1], 10.0 * expected.moment, 3e-5 * 10.0 * scale[1]) << sigma;
      for (std::size_t m = 0; m < growth.mode_count(); ++m) {
        EXPECT_NEAR(forces[static_cast<Eigen::Index>(2 + m)], 10.0 * expected.modal[m], 3e-5 * 10.0 * scale[2 + m])
            << sigma << " mode " << m;
      }
    }
  }
}

// A wind with a corner at every node (a zigzag on a slow swell): the forces against the
// convolution of the step growth functions with the wind's slope, by quadrature.
TEST(DistanceGrowthKernel, AWindLinearBetweenNodesGivesTheConvolutionOfTheKernelWithIt) {
  const auto growth = growth_at_70s();
  const auto wind = wind_of([](double a) {
    const int node = static_cast<int>(std::lround(a / 25.0));
    return 8.0 + 6.0 * std::sin(a / 700.0) + (node % 2 == 0 ? 1.5 : -1.5) + 0.01 * (node % 7);
  });
  const double start = 500.0;
  for (const Representation rep : {Representation::PurePenetration, Representation::PenetrationWithLiftGrowth}) {
    const DistanceGrowthKernel kernel(growth, rep);
    const auto scale = step_force_scales(growth, rep, kernel.reach_m());
    DistanceGrowthKernel::SearchHints hints;
    Eigen::VectorXd forces(static_cast<Eigen::Index>(kernel.force_count())), hinted(forces.size());
    // Near the start (the step at the record's start within reach), and past the reach.
    for (const double s : {512.5, 537.0, 700.0, 1013.3, 1777.7, 1778.9, 3000.0, 5999.0}) {
      kernel.forces(wind, start, s, forces);
      kernel.forces(wind, start, s, hinted, &hints);
      EXPECT_EQ(forces, hinted) << "the hints change only where the search starts";
      const Eigen::VectorXd expected = forces_by_quadrature(growth, rep, wind, start, kernel.reach_m(), s);
      for (Eigen::Index f = 0; f < forces.size(); ++f) {
        EXPECT_NEAR(forces[f], expected[f], 3e-5 * 10.0 * scale[static_cast<std::size_t>(f)]) << s << " force " << f;
      }
    }
  }
}

// Instantaneous immersion: the steady forces times the wind at the nose; nothing below the
// record's start, and a refusal above the table.
TEST(DistanceGrowthKernel, ImmersionIsTheSteadyForcesTimesTheWindAtTheNose) {
  const auto growth = growth_at_70s();
  const auto wind = wind_of([](double a) { return 0.002 * a; });
  const DistanceGrowthKernel kernel(growth, Representation::InstantaneousImmersion);
  Eigen::VectorXd forces(static_cast<Eigen::Index>(kernel.force_count()));
  kernel.forces(wind, 100.0, 2000.0, forces);
  EXPECT_NEAR(forces[0], growth.steady_state().normal_force * 4.0, 1e-12 * std::abs(growth.steady_state().normal_force));
  kernel.forces(wind, 100.0, 50.0, forces);
  EXPECT_EQ(forces.cwiseAbs().maxCoeff(), 0.0);
  const DistanceGrowthKernel lift(growth, Representation::PenetrationWithLiftGrowth);
  EXPECT_THROW(lift.forces(wind, 100.0, 6001.0, forces), std::out_of_range);
}

}  // namespace
}  // namespace aeroresp::response
