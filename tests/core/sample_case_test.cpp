// The report's sample case (Tables 4-8 and 4-9) through the public core API.
// Tolerances: 0.1% on distances and times, 0.05 kt on speeds, as the figures
// are printed; the figures are the report's (AFFDL-TR-73-21 Vol III Book 2,
// Tables 4-8 and 4-9), restored where the scan is plainly wrong as docs/method.md
// ("Report against computed") says.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

constexpr double kt = 0.05;
double pct(double value) { return 0.001 * value; }

class SampleCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    aircraft_ = Aircraft::build(reference::sample_aircraft());
    SolveOptions options;
    options.record_history = true;
    takeoff_ = solve_takeoff(*aircraft_, reference::sample_conditions(), reference::sample_takeoff_rules(), options);
    landing_ = solve_landing(*aircraft_, reference::sample_conditions(), reference::sample_landing_rules(), options);
  }
  static const HistoryRow& row(const std::vector<HistoryRow>& history, int segment, int iteration) {
    auto it = std::find_if(history.begin(), history.end(), [&](const HistoryRow& r) {
      return r.segment == segment && r.iteration == iteration && !r.integration_step;
    });
    if (it == history.end()) throw std::runtime_error("no row for segment " + std::to_string(segment));
    return *it;
  }
  static std::vector<std::string> messages(const std::vector<Warning>& warnings, const std::string& code) {
    std::vector<std::string> out;
    for (const Warning& w : warnings)
      if (w.code == code) out.push_back(w.message);
    return out;
  }
  static inline std::shared_ptr<const Aircraft> aircraft_;
  static inline TakeoffResult takeoff_;
  static inline LandingResult landing_;
};

TEST_F(SampleCase, TakeoffSpeeds) {
  EXPECT_EQ(takeoff_.status, TakeoffStatus::balanced);
  EXPECT_NEAR(takeoff_.v1_kt, 82.49, kt);
  EXPECT_NEAR(takeoff_.vr_kt, 89.66, kt);
  EXPECT_NEAR(takeoff_.vlof_kt, 91.80, kt);
}

TEST_F(SampleCase, TakeoffDistancesAndTimes) {
  EXPECT_NEAR(takeoff_.continued_distance_ft, 2405.47, pct(2405.47));
  EXPECT_NEAR(takeoff_.continued_time_s, 28.22, pct(28.22));
  EXPECT_NEAR(takeoff_.aborted_distance_ft, 2405.43, pct(2405.43));
  EXPECT_NEAR(takeoff_.aborted_time_s, 34.27, pct(34.27));
  EXPECT_NEAR(takeoff_.balanced_field_length_ft, 2405.47, pct(2405.47));
  EXPECT_EQ(takeoff_.balance_iterations, 4);
  EXPECT_LE(std::abs(takeoff_.continued_distance_ft - takeoff_.aborted_distance_ft), 2.0);
}

TEST_F(SampleCase, LiftoffSpeedRaisesToAvoidGroundContact) {
  const auto raises = messages(takeoff_.warnings, "VLO_INCREASED");
  ASSERT_EQ(raises.size(), 3u);
  EXPECT_NE(raises[0].find("AIRPLANE LIFTS OFF AT ALPHA = 20.830 DEG  VLO INCREASED TO 1.060 TIMES VMCAIR"), std::string::npos) << raises[0];
  EXPECT_NE(raises[1].find("1.070 TIMES VMCAIR"), std::string::npos);
  EXPECT_NE(raises[2].find("1.080 TIMES VMCAIR"), std::string::npos);
  EXPECT_NEAR(takeoff_.liftoff_speed_factor, 1.08, 1e-12);
  EXPECT_NEAR(takeoff_.liftoff_alpha_deg, 19.758, 0.001);
  EXPECT_NEAR(takeoff_.liftoff_cl, 3.10163, 5e-6);
  EXPECT_NEAR(takeoff_.liftoff_cd, 1.20571, 5e-6);
}

TEST_F(SampleCase, FirstAbortedRunFromVmcg) {
  const HistoryRow& stop = row(takeoff_.history, 9, 0);
  EXPECT_NEAR(stop.distance_ft, 717.122, pct(717.122));
  EXPECT_NEAR(stop.time_s, 11.150, pct(11.150));
  EXPECT_NEAR(stop.cl, -0.95023, 5e-6);  // dumpers out at rest: DCLSP = -2.0
  EXPECT_NEAR(stop.thrust_lb, 490.0, 1e-9);
  const HistoryRow& v1 = row(takeoff_.history, 7, 0);
  EXPECT_NEAR(v1.airspeed_kt, 65.0, 1e-9);
  EXPECT_NEAR(v1.lift_lb, 18751.650, 0.001);  // printed to the last digit
  EXPECT_NEAR(v1.thrust_lb, 50813.672, 0.001);
}

TEST_F(SampleCase, RotationSegment) {
  EXPECT_NEAR(takeoff_.rotation_ft, 380.39, pct(380.39));
  EXPECT_NEAR(takeoff_.rotation_s, 2.470, pct(2.470));
}

TEST_F(SampleCase, TakeoffStallSpeedIsWhatTheListingComputes) {
  // The report prints 79.97 kt; the listing with this deck computes 79.04 kt
  // (1.2% less). VMCA governs the liftoff speed, so nothing else depends on
  // it. See docs/method.md, "The takeoff stall speed".
  EXPECT_NEAR(takeoff_.vstall_kt, 79.04, kt);
  EXPECT_NEAR(79.97 - takeoff_.vstall_kt, 0.93, 0.05);
}

TEST_F(SampleCase, LandingSpeedsAndGlideSlope) {
  EXPECT_EQ(landing_.status, LandingStatus::ok);
  EXPECT_NEAR(landing_.approach_speed_kt, 78.05, kt);
  EXPECT_NEAR(landing_.stall_speed_kt, 68.45, kt);
  EXPECT_NEAR(landing_.glide_slope_deg, -5.226, 0.001);
  EXPECT_NEAR(landing_.touchdown_alpha_deg, 9.579, 0.001);
  const auto resets = messages(landing_.warnings, "GAMMA_RESET");
  ASSERT_EQ(resets.size(), 1u);
  EXPECT_EQ(resets[0], "MAXIMUM RATE-OF-SINK EXCEEDED. GAMMA RESET TO -5.226 DEG");
}

TEST_F(SampleCase, LandingDistancesAndTimes) {
  EXPECT_NEAR(landing_.air_distance_ft, 546.6, pct(546.6));
  EXPECT_NEAR(landing_.air_time_s, 4.17, pct(4.17));
  EXPECT_NEAR(landing_.ground_distance_ft, 747.0, pct(747.0));
  EXPECT_NEAR(landing_.ground_time_s, 11.07, pct(11.07));
  EXPECT_NEAR(landing_.total_distance_ft, 1293.6, pct(1293.6));
  EXPECT_NEAR(landing_.total_time_s, 15.24, pct(15.24));
  EXPECT_NEAR(landing_.nosedown_distance_ft, 70.777, pct(70.777));
  EXPECT_NEAR(landing_.nosedown_time_s, 0.544, pct(0.544));
  EXPECT_NEAR(landing_.braking_distance_ft, 676.19, pct(676.19));
  EXPECT_NEAR(landing_.braking_time_s, 10.527, pct(10.527));
}

TEST_F(SampleCase, TouchdownRowToTheLastPrintedDigit) {
  const HistoryRow& td = row(landing_.history, 1, 0);
  EXPECT_NEAR(td.cl, 4.52252, 5e-6);
  EXPECT_NEAR(td.lift_lb, 123822.833, 0.001);
  EXPECT_NEAR(td.thrust_lb, 63788.916, 0.001);
  EXPECT_NEAR(td.cd, 2.37733, 5e-6);
  EXPECT_NEAR(td.theta_deg, 4.353, 0.0005);
  EXPECT_NEAR(td.rate_of_climb_fpm, -720.000, 0.0005);
  EXPECT_NEAR(landing_.climb_rate_available_touchdown_fpm, -1562.396, 0.0005);
}

TEST_F(SampleCase, HistoryHasEveryStepOnlyWhenAsked) {
  EXPECT_GT(std::count_if(takeoff_.history.begin(), takeoff_.history.end(),
                          [](const HistoryRow& r) { return r.integration_step; }),
            100);
  const TakeoffResult bare =
      solve_takeoff(*aircraft_, reference::sample_conditions(), reference::sample_takeoff_rules());
  EXPECT_TRUE(bare.history.empty());
  EXPECT_EQ(bare.continued_distance_ft, takeoff_.continued_distance_ft);
}

TEST_F(SampleCase, RunsDoNotDependOnWhatRanBefore) {
  // The same case after a heavier one gives bit-identical answers.
  Conditions heavy = reference::sample_conditions();
  heavy.weight_lb = 150000;
  solve_takeoff(*aircraft_, heavy, reference::sample_takeoff_rules());
  const TakeoffResult again =
      solve_takeoff(*aircraft_, reference::sample_conditions(), reference::sample_takeoff_rules());
  EXPECT_EQ(again.v1_kt, takeoff_.v1_kt);
  EXPECT_EQ(again.aborted_distance_ft, takeoff_.aborted_distance_ft);
}

}  // namespace
