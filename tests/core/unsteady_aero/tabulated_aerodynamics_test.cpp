#include "core/unsteady_aero/tabulated_aerodynamics.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "core/flutter/pk_method.hpp"
#include "core/flutter/typical_section.hpp"

namespace aeroresp::flutter {
namespace {

TypicalSection seed_section(AerodynamicTheory theory) {
  TypicalSection s;  // seed App. I section: a = -0.2, x_alpha = 0.2, r^2 = 0.25, mu = 30
  s.elastic_axis_a = -0.2;
  s.center_of_gravity_x_alpha = 0.2;
  s.radius_of_gyration_squared = 0.25;
  s.mass_ratio_mu = 30.0;
  s.frequency_ratio_sigma = 0.8;
  s.theory = theory;
  return s;
}

TEST(TabulatedAerodynamics, InterpolatesTheExactMatrixClosely) {
  for (auto [theory, mach] : {std::pair{AerodynamicTheory::Supersonic, 1.5}, std::pair{AerodynamicTheory::Theodorsen, 0.0}}) {
    const FlutterModel model = typical_section_model(seed_section(theory));
    const TabulatedAerodynamics table(model.aerodynamic_matrix, {mach}, 1e-3, 10.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> log_k(std::log(1e-3), std::log(10.0));
    for (int i = 0; i < 200; ++i) {
      const double k = std::exp(log_k(rng));
      const Eigen::MatrixXcd exact = model.aerodynamic_matrix(k, mach);
      EXPECT_LT((table(k, mach) - exact).norm(), 5e-6 * exact.norm()) << "k = " << k;
    }
  }
}

TEST(TabulatedAerodynamics, FallsBackToTheExactFunctionOutsideTheTable) {
  const FlutterModel model = typical_section_model(seed_section(AerodynamicTheory::Supersonic));
  const TabulatedAerodynamics table(model.aerodynamic_matrix, {2.0}, 0.01, 1.0);
  EXPECT_EQ(table(5.0, 2.0), model.aerodynamic_matrix(5.0, 2.0));   // above the grid
  EXPECT_EQ(table(0.5, 1.7), model.aerodynamic_matrix(0.5, 1.7));   // Mach not tabulated
  EXPECT_THROW(TabulatedAerodynamics(model.aerodynamic_matrix, {2.0}, 1.0, 0.5), std::invalid_argument);
}

TEST(TabulatedAerodynamics, PkFlutterSpeedIsUnchangedByTabulation) {
  const TypicalSection s = seed_section(AerodynamicTheory::Supersonic);
  FlutterModel model = typical_section_model(s);
  std::vector<double> us;
  for (int i = 0; i < 120; ++i) us.push_back(0.1 + 6.0 * i / 119.0);
  const FlutterSolution exact = solve_pk(model, s.condition(2.0), us);
  model.aerodynamic_matrix = TabulatedAerodynamics(model.aerodynamic_matrix, {2.0}, 1e-3, 20.0).as_function();
  const FlutterSolution tabulated = solve_pk(model, s.condition(2.0), us);
  ASSERT_NE(exact.first_flutter(), nullptr);
  ASSERT_NE(tabulated.first_flutter(), nullptr);
  EXPECT_NEAR(tabulated.first_flutter()->speed_ratio / exact.first_flutter()->speed_ratio, 1.0, 1e-5);
}

}  // namespace
}  // namespace aeroresp::flutter
