#include "core/statistics/ratio_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/statistics/extreme_excursions.hpp"
#include "tests/core/statistics/cr326_figure_25_27_points.hpp"

namespace aeroresp::statistics {
namespace {

using Type = ExtremePoint::Type;

ExcursionStatistics stats_of(const std::vector<double>& values, double scale = 1.0) {
  std::vector<ExtremePoint> points;
  Type type = Type::Min;
  for (std::size_t k = 0; k < values.size(); ++k) {
    points.push_back({50.0 * static_cast<double>(k), scale * values[k], type});
    type = type == Type::Max ? Type::Min : Type::Max;
  }
  return analyze_extremes(points);
}

const std::vector<double> kEta1 = {1.0, 3.0, 1.5, 3.4, 0.8, 2.9, 1.2};
const std::vector<double> kXi1 = {0.2, 0.9, 0.1, 1.3, 0.4, 1.0};

TEST(RatioTable, IdenticalSetsGiveOne) {
  BandStatistics band;
  for (const char* rep : {"II", "PP", "PWLG"}) {
    band[rep]["eta1"] = stats_of(kEta1);
    band[rep]["xi1"] = stats_of(kXi1);
  }
  const auto rows = ratio_table(band, 70.0, "PWLG");
  ASSERT_EQ(rows.size(), 4u);  // 2 coordinates x (II, PP); the reference itself is excluded
  // Ordered by coordinate, then representation, as CR-326 Tables III-IV read.
  EXPECT_EQ(rows[0].coordinate, "eta1");
  EXPECT_EQ(rows[0].representation, "II");
  EXPECT_EQ(rows[1].representation, "PP");
  EXPECT_EQ(rows[2].coordinate, "xi1");
  for (const RatioRow& r : rows) {
    EXPECT_EQ(r.flight_time_s, 70.0);
    EXPECT_DOUBLE_EQ(r.average_ratio, 1.0);
    EXPECT_DOUBLE_EQ(r.observed_max_ratio, 1.0);
    EXPECT_DOUBLE_EQ(r.expected_max_ratio, 1.0);
  }
}

TEST(RatioTable, ScaledSetGivesTheScale) {
  BandStatistics band;
  band["PWLG"]["eta1"] = stats_of(kEta1);
  band["II"]["eta1"] = stats_of(kEta1, 1.1);
  const auto rows = ratio_table(band, 70.0, "PWLG");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].average_ratio, 1.1, 1e-14);
  EXPECT_NEAR(rows[0].observed_max_ratio, 1.1, 1e-14);
  EXPECT_NEAR(rows[0].expected_max_ratio, 1.1, 1e-14);
  // Any reference can be chosen: the inverse.
  const auto inverse = ratio_table(band, 70.0, "II");
  ASSERT_EQ(inverse.size(), 1u);
  EXPECT_EQ(inverse[0].representation, "PWLG");
  EXPECT_NEAR(inverse[0].expected_max_ratio, 1.0 / 1.1, 1e-14);
}

TEST(RatioTable, ZeroReferenceGivesNaN) {
  BandStatistics band;
  band["PWLG"]["eta1"] = stats_of({-1.0, 1.0, -1.0, 1.0});  // local average 0
  band["II"]["eta1"] = stats_of({-1.0, 1.2, -1.0, 1.0});
  const auto rows = ratio_table(band, 70.0, "PWLG");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(std::isnan(rows[0].average_ratio));
  EXPECT_NEAR(rows[0].observed_max_ratio, 1.2, 1e-14);
}

TEST(RatioTable, MissingReferenceOrCoordinateThrows) {
  BandStatistics band;
  band["II"]["eta1"] = stats_of(kEta1);
  EXPECT_THROW(ratio_table(band, 70.0, "PWLG"), std::invalid_argument);
  band["PWLG"]["xi1"] = stats_of(kXi1);
  EXPECT_THROW(ratio_table(band, 70.0, "PWLG"), std::invalid_argument);  // no PWLG eta1
}

// CR-326 Table III, profile 1, 1st bending, 70 s: II/PWLG = 1.0024 (average), 1.0129 (observed
// max), 1.0110 (expected max), from the responses of Fig. 25 (II) and Fig. 27 (PWLG). The
// printed MAX/MIN lists go through the automatic selection (the OCR of Fig. 25's check marks is
// too garbled to read; on Fig. 27 the selection gives exactly the checked rows).

TEST(RatioTable, ReproducesCR326TableIIIFirstBending70s) {
  EnvelopeSelection selection;
  selection.include_record_ends = true;  // CR-326's lists start and end with the window
  BandStatistics band;
  band["II"]["eta1"] = analyze_extremes(select_envelope_extremes(aeroresp::testing::kFig25Altitude, aeroresp::testing::kFig25Value, selection));
  band["PWLG"]["eta1"] = analyze_extremes(select_envelope_extremes(aeroresp::testing::kFig27Altitude, aeroresp::testing::kFig27Value, selection));
  EXPECT_EQ(band["II"]["eta1"].points.size(), 20u);  // the same four wiggle rows dropped
  EXPECT_EQ(band["PWLG"]["eta1"].points.size(), 20u);
  const auto rows = ratio_table(band, 70.0, "PWLG");
  ASSERT_EQ(rows.size(), 1u);
  const RatioRow& r = rows[0];
  std::printf("CR-326 Table III, 1st bending, 70 s, II/PWLG: average %.4f (printed 1.0024), observed max %.4f "
              "(1.0129), expected max %.4f (1.0110)\n",
              r.average_ratio, r.observed_max_ratio, r.expected_max_ratio);
  EXPECT_NEAR(r.average_ratio, 1.0024, 3e-4);
  EXPECT_NEAR(r.observed_max_ratio, 1.0129, 1e-4);
  EXPECT_NEAR(r.expected_max_ratio, 1.0110, 1e-4);
}

}  // namespace
}  // namespace aeroresp::statistics
