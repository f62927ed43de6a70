#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/body_of_revolution.hpp"
#include "core/geometry/mode_shape.hpp"
#include "core/parameter_error.hpp"
#include "tests/core/aero/c5_test_body.hpp"

namespace aeroresp::geometry {
namespace {

TEST(BodyOfRevolution, RadiusAreaAndTheirSlopes) {
  const auto body = testing::c5_body();
  EXPECT_NEAR(body.length_m(), 105.6067, 1e-12);
  EXPECT_NEAR(body.base_diameter_m(), 10.058, 1e-12);
  EXPECT_NEAR(body.radius_m(40.0), 3.302 + (5.029 - 3.302) * (40.0 - 37.358) / (42.781 - 37.358), 1e-12);
  EXPECT_NEAR(body.radius_slope(15.0), 0.0, 0.0);
  const double x = 25.0, h = 1e-6;
  EXPECT_NEAR(body.area_slope_m(x), (body.area_m2(x + h) - body.area_m2(x - h)) / (2 * h), 1e-6);
  EXPECT_EQ(body.lifting_segments().size(), 4u);  // the four conic regions of CR-326 Fig. 41
  EXPECT_NEAR(body.lifting_segments()[0].apex_station_m(), 0.0, 1e-12);
}

TEST(BodyOfRevolution, PenetrationTimeIsStationOverSpeed) {
  EXPECT_DOUBLE_EQ(BodyOfRevolution::penetration_time_s(37.358, 401.699), 37.358 / 401.699);
}

TEST(BodyOfRevolution, RejectsMalformedChains) {
  EXPECT_THROW(BodyOfRevolution({0.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(BodyOfRevolution({0.0, 2.0, 1.0}, {0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(BodyOfRevolution({0.0, 1.0}, {0.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(BodyOfRevolution({0.5, 1.0}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(BodyOfRevolution({0.0, 1.0}, {0.0}), std::invalid_argument);
}

TEST(ModeShape, NormalizedToOneAtTheGimbal) {
  const ModeShape y({0, 10, 20, 30, 40}, {2.0, 0.5, -1.0, 0.4, 3.0}, 40.0);
  EXPECT_NEAR(y.value(40.0), 1.0, 1e-14);
  EXPECT_NEAR(y.value(0.0), 2.0 / 3.0, 1e-14);
  EXPECT_THROW(ModeShape({0, 1, 2}, {1.0, 0.0, -1.0}, 1.0), std::invalid_argument);
}

TEST(ModeShape, QuadraticFitIsExactForQuadraticsAndReportsItsError) {  // CR-326 (II-27)-(II-30)
  std::vector<double> x, y, z;
  for (int i = 0; i <= 20; ++i) {
    x.push_back(i * 5.0);
    y.push_back(0.3 - 0.02 * x.back() + 3e-4 * x.back() * x.back());
    z.push_back(std::cos(0.06 * x.back()));
  }
  const ModeShape quad(x, y, 100.0), wavy(x, z, 100.0);
  const ConicSegment seg{37.358, 42.781, 3.302, 5.029};
  const auto fit = fit_quadratic(quad, seg);
  EXPECT_LT(fit.max_abs_error, 1e-12);
  for (double s = seg.x_start_m; s <= seg.x_end_m; s += 0.5) EXPECT_NEAR(fit.value(s), quad.value(s), 1e-12);
  const ConicSegment long_seg{0.0, 60.0, 0.0, 5.0};
  const auto rough = fit_quadratic(wavy, long_seg);
  EXPECT_GT(rough.max_abs_error, 0.05);  // a quadratic cannot follow a cosine over 60 m
}

// The body's rules name the station or radius that breaks them, relative to the body's parameters.
std::string body_error_path(std::vector<double> stations, std::vector<double> radii) {
  try {
    BodyOfRevolution body(std::move(stations), std::move(radii));
  } catch (const ParameterError& e) {
    return e.path();
  }
  return "accepted";
}

TEST(BodyOfRevolution, EachRuleNamesTheStationOrRadiusThatBreaksIt) {
  EXPECT_EQ(body_error_path({0.0, 2.0, 1.0}, {0.5, 1.0, 1.0}), "/stations_m/2");
  EXPECT_EQ(body_error_path({0.5, 2.0}, {0.5, 1.0}), "/stations_m/0");
  EXPECT_EQ(body_error_path({0.0, 2.0, 3.0}, {0.5, -1.0, 1.0}), "/radii_m/1");
  EXPECT_EQ(body_error_path({0.0, 2.0}, {0.5}), "/radii_m");
  EXPECT_EQ(body_error_path({0.0, 2.0}, {0.0, 0.0}), "/radii_m");
  EXPECT_EQ(body_error_path({0.0}, {0.5}), "/stations_m");
  EXPECT_EQ(body_error_path({0.0, 2.0}, {0.5, 1.0}), "accepted");
}

}  // namespace
}  // namespace aeroresp::geometry
