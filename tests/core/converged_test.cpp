// The converged-accuracy mode: the 1973 equations integrated to a tolerance,
// events found on the integrated state, the balance closed to 0.01 ft.
#include <gtest/gtest.h>

#include <cmath>

#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "random_cases.hpp"
#include "test_aircraft.hpp"

using namespace milstol;
using fixtures::balanced;

namespace {

SolveOptions converged(double tolerance, bool history = false) {
  SolveOptions o;
  o.accuracy = {Accuracy::converged, tolerance};
  o.record_history = history;
  return o;
}

class Converged : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions sample = reference::sample_conditions();
  TakeoffRules takeoff_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();
};

TEST_F(Converged, FaithfulStaysTheDefault) {
  EXPECT_EQ(SolveOptions{}.accuracy.mode, Accuracy::faithful);
  EXPECT_NEAR(solve_takeoff(*aircraft, sample, takeoff_rules).v1_kt, 82.493, 0.001);
}

TEST_F(Converged, TighteningTheToleranceTenfoldMovesTheSampleByLessThanATenthOfAFoot) {
  for (double tolerance : {1e-7, 1e-8, 1e-9}) {
    const TakeoffResult t = solve_takeoff(*aircraft, sample, takeoff_rules, converged(tolerance));
    const TakeoffResult tight = solve_takeoff(*aircraft, sample, takeoff_rules, converged(tolerance / 10));
    ASSERT_EQ(t.status, TakeoffStatus::balanced);
    ASSERT_EQ(tight.status, TakeoffStatus::balanced);
    EXPECT_LT(std::abs(t.balanced_field_length_ft - tight.balanced_field_length_ft), 0.1) << tolerance;
    EXPECT_LT(std::abs(t.v1_kt - tight.v1_kt), 0.001) << tolerance;
    const LandingResult l = solve_landing(*aircraft, sample, landing_rules, converged(tolerance));
    const LandingResult l_tight = solve_landing(*aircraft, sample, landing_rules, converged(tolerance / 10));
    ASSERT_EQ(l.status, LandingStatus::ok);
    EXPECT_LT(std::abs(l.total_distance_ft - l_tight.total_distance_ft), 0.1) << tolerance;
  }
}

TEST_F(Converged, TighteningTenfoldMovesLessThanATenthOfAFootOverRandomCases) {
  fixtures::Draw draw(11);
  const TakeoffRules stall_rules = fixtures::stall_set_liftoff_rules();
  for (int i = 0; i < 24; ++i) {
    Conditions c;
    c.weight_lb = draw(100000, 160000);
    c.runway_altitude_ft = draw(0, 8000);
    c.headwind_kt = draw(0, 20);
    c.atmosphere = {DayType::user_temperature, draw(30, 115)};
    const TakeoffRules& rules = i % 2 ? stall_rules : takeoff_rules;
    const TakeoffResult t = solve_takeoff(*aircraft, c, rules, converged(1e-8));
    const TakeoffResult tight = solve_takeoff(*aircraft, c, rules, converged(1e-9));
    ASSERT_TRUE(balanced(t)) << i << " " << to_string(t.status);
    EXPECT_EQ(t.status, solve_takeoff(*aircraft, c, rules).status) << i;
    EXPECT_LT(std::abs(t.balanced_field_length_ft - tight.balanced_field_length_ft), 0.1) << i;
    if (t.status == TakeoffStatus::balanced) {
      EXPECT_LE(std::abs(t.continued_distance_ft - t.aborted_distance_ft), 0.01) << i;
    }
    const LandingResult l = solve_landing(*aircraft, c, landing_rules, converged(1e-8));
    const LandingResult l_tight = solve_landing(*aircraft, c, landing_rules, converged(1e-9));
    ASSERT_EQ(l.status, LandingStatus::ok) << i;
    EXPECT_LT(std::abs(l.total_distance_ft - l_tight.total_distance_ft), 0.1) << i;
  }
}

TEST_F(Converged, TheBalanceClosesToAHundredthOfAFoot) {
  const TakeoffResult t = solve_takeoff(*aircraft, sample, takeoff_rules, converged(1e-8));
  ASSERT_EQ(t.status, TakeoffStatus::balanced);
  EXPECT_LE(std::abs(t.continued_distance_ft - t.aborted_distance_ft), 0.01);
  const TakeoffResult faithful = solve_takeoff(*aircraft, sample, takeoff_rules);
  EXPECT_GT(std::abs(faithful.continued_distance_ft - faithful.aborted_distance_ft), 0.01);  // 0.04 ft
}

// The sample's discretization error, as docs/method.md reports it: the
// takeoff is within 0.1 ft; the listed landing is 10.3 ft long, from the late
// switch of brakes, dumpers and reverse at the 0.2 s step after 2 s and the
// nosedown speed extrapolated the wrong way.
TEST_F(Converged, TheSampleAgainstTheFaithfulRun) {
  const TakeoffResult f = solve_takeoff(*aircraft, sample, takeoff_rules);
  const TakeoffResult c = solve_takeoff(*aircraft, sample, takeoff_rules, converged(1e-10));
  EXPECT_NEAR(c.balanced_field_length_ft, 2405.346, 0.005);
  EXPECT_NEAR(f.balanced_field_length_ft - c.balanced_field_length_ft, 0.065, 0.005);
  EXPECT_NEAR(c.v1_kt, 82.4755, 0.0005);
  EXPECT_EQ(c.vlof_kt, f.vlof_kt);  // the same 1.08 x VMCA
  const LandingResult lf = solve_landing(*aircraft, sample, landing_rules);
  const LandingResult lc = solve_landing(*aircraft, sample, landing_rules, converged(1e-10));
  EXPECT_NEAR(lc.total_distance_ft, 1283.325, 0.005);
  EXPECT_NEAR(lf.total_distance_ft - lc.total_distance_ft, 10.29, 0.01);
  EXPECT_NEAR(lc.nosedown_speed_kt - lf.nosedown_speed_kt, 0.277, 0.001);
}

TEST_F(Converged, EventsLieOnTheIntegratedState) {
  const TakeoffResult t = solve_takeoff(*aircraft, sample, takeoff_rules, converged(1e-8, true));
  ASSERT_EQ(t.status, TakeoffStatus::balanced);
  const HistoryRow* ground_run_end = nullptr;
  const HistoryRow* stop = nullptr;
  const HistoryRow* rotation_end = nullptr;
  for (const HistoryRow& r : t.history) {
    if (!r.integration_step) continue;
    if (r.segment == 10) ground_run_end = &r;
    if (r.segment == 8 && r.iteration == t.balance_iterations) stop = &r;
    if (r.segment == 4) rotation_end = &r;
  }
  ASSERT_TRUE(ground_run_end && stop && rotation_end);
  EXPECT_NEAR(ground_run_end->airspeed_kt, t.v1_kt, 1e-7);
  EXPECT_NEAR(ground_run_end->distance_ft, t.ground_run_to_v1_ft, 1e-9);
  EXPECT_NEAR(rotation_end->theta_deg, 0.0, 1e-7);
  EXPECT_NEAR(rotation_end->airspeed_kt, t.vr_kt, 1e-9);
  EXPECT_NEAR(stop->airspeed_kt, 0.0, 1e-6);  // no wind: the stop is at zero airspeed
}

TEST_F(Converged, TimedSwitchesHappenAtTheirTimes) {
  TakeoffRules rules = takeoff_rules;
  rules.reaction_time_s = 0.7;  // off the listing's 0.5 s grid
  const TakeoffResult t = solve_takeoff(*aircraft, sample, rules, converged(1e-8, true));
  ASSERT_EQ(t.status, TakeoffStatus::balanced);
  bool row_at_switch = false;
  for (const HistoryRow& r : t.history) {
    if (r.segment != 8 || !r.integration_step || r.iteration != t.balance_iterations) continue;
    if (std::abs(r.time_s - 0.7) < 1e-12) row_at_switch = true;
    if (r.time_s < 0.7 - 1e-12) {
      EXPECT_EQ(r.throttle, 1.0) << r.time_s;
    }
    if (r.time_s > 0.7 + 1e-12) {
      EXPECT_EQ(r.throttle, 0.0) << r.time_s;
    }
  }
  EXPECT_TRUE(row_at_switch);
}

TEST_F(Converged, TheFieldLimitedWeightFedBackFitsTheRunwayWithinAFoot) {
  for (double runway_ft : {2300.0, 2500.0}) {
    WeightLimitQuery q;
    q.conditions = sample;
    q.distance_available_ft = runway_ft;
    q.min_weight_lb = 100000;
    q.max_weight_lb = 200000;
    const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, q, takeoff_rules, converged(1e-8));
    ASSERT_EQ(limit.status, WeightLimitStatus::found) << runway_ft;
    ASSERT_FALSE(limit.distance_jumps) << runway_ft;
    Conditions c = sample;
    c.weight_lb = limit.weight_lb;
    const TakeoffResult t = solve_takeoff(*aircraft, c, takeoff_rules, converged(1e-8));
    EXPECT_LE(t.balanced_field_length_ft, runway_ft);
    EXPECT_LE(runway_ft - t.balanced_field_length_ft, 1.0) << runway_ft;
  }
}

TEST_F(Converged, ToleranceOutsideItsRangeIsRefused) {
  for (double bad : {0.0, 1e-13, 1e-2, std::nan("")}) {
    try {
      solve_takeoff(*aircraft, sample, takeoff_rules, converged(bad));
      ADD_FAILURE() << bad;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), "tolerance");
    }
  }
  SolveOptions faithful;
  faithful.accuracy.tolerance = 0.0;  // ignored unless converged
  EXPECT_NO_THROW(solve_landing(*aircraft, sample, landing_rules, faithful));
}

TEST(ConvergedConfigurations, EveryConfigurationConvergesLikeItsFaithfulRun) {
  struct Case {
    AircraftDefinition definition;
    double weight_lb;
  };
  for (const Case& k : {Case{fixtures::mechanical_flap_aircraft(), 100000},
                        Case{fixtures::internally_blown_aircraft(), 90000}}) {
    const auto aircraft = Aircraft::build(k.definition);
    Conditions c;
    c.weight_lb = k.weight_lb;
    c.runway_altitude_ft = 1000;
    const TakeoffResult f = solve_takeoff(*aircraft, c, fixtures::test_takeoff_rules());
    const TakeoffResult t = solve_takeoff(*aircraft, c, fixtures::test_takeoff_rules(), converged(1e-8));
    const TakeoffResult tight = solve_takeoff(*aircraft, c, fixtures::test_takeoff_rules(), converged(1e-9));
    EXPECT_EQ(t.status, f.status) << k.definition.name;
    EXPECT_LT(std::abs(t.balanced_field_length_ft - tight.balanced_field_length_ft), 0.1) << k.definition.name;
    EXPECT_NEAR(t.balanced_field_length_ft, f.balanced_field_length_ft, 0.02 * f.balanced_field_length_ft);
    const LandingResult lf = solve_landing(*aircraft, c, fixtures::test_landing_rules());
    const LandingResult l = solve_landing(*aircraft, c, fixtures::test_landing_rules(), converged(1e-8));
    EXPECT_EQ(l.status, lf.status) << k.definition.name;
    EXPECT_NEAR(l.total_distance_ft, lf.total_distance_ft, 0.03 * lf.total_distance_ft);
  }
}

}  // namespace
