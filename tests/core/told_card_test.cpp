// The TOLD card on the sample (135,000 lb, 2,500 ft, hot day): the order
// of its speeds over runway lengths, the balanced point against the 1973
// balancing loop, the acceleration check against a time history, the
// runway too short for a decision speed, the landing, the tires.
#include <gtest/gtest.h>

#include <cmath>

#include "milstol/reference_case.hpp"
#include "milstol/told.hpp"
#include "told_sample.hpp"

using namespace milstol;

namespace {

using fixtures::sample_on_runway;

class ToldCard_ : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  ToldRules rules = fixtures::sample_told_rules();

  ToldCard card(double tora_ft, Accuracy mode = Accuracy::faithful) const {
    SolveOptions o;
    o.accuracy.mode = mode;
    return solve_told(*aircraft, sample_on_runway(tora_ft), rules, o);
  }
};

TEST_F(ToldCard_, SpeedsAreOrderedOverRunwayLengths) {
  double previous_refusal_kt = 0, previous_go_kt = 1e9;
  for (double tora_ft : {2200.0, 2400.0, 2500.0, 2600.0, 2800.0, 3000.0, 3200.0}) {
    const ToldCard k = card(tora_ft);
    ASSERT_NE(k.status, ToldStatus::takeoff_not_solved) << tora_ft;
    const ToldTakeoff& t = k.takeoff;
    const DecisionSpeed& d = t.decision;
    if (d.status == DecisionStatus::exists) {
      EXPECT_LE(t.vmcg.kt, d.s1.kt) << tora_ft;
      EXPECT_LE(t.minimum_go.speed.kt, d.s1.kt) << tora_ft;
      EXPECT_LE(d.s1.kt, t.refusal.speed.kt) << tora_ft;
      EXPECT_LE(d.s1.kt, t.rotation_speed.kt) << tora_ft;
    }
    // Until the stop fits from VLOF itself, each 200 ft more lets it start faster.
    if (t.refusal.status == RefusalStatus::found) {
      EXPECT_GT(t.refusal.speed.kt, previous_refusal_kt + 1.0) << tora_ft;
      EXPECT_NEAR(t.refusal.accelerate_stop_distance_ft, tora_ft, 0.01) << tora_ft;
    } else {
      EXPECT_EQ(t.refusal.speed.kt, t.liftoff_speed.kt) << tora_ft;
      EXPECT_LE(t.refusal.accelerate_stop_distance_ft, tora_ft) << tora_ft;
    }
    ASSERT_EQ(t.minimum_go.status, GoStatus::found) << tora_ft;
    EXPECT_LT(t.minimum_go.speed.kt, previous_go_kt - 1.0) << tora_ft;
    EXPECT_NEAR(t.minimum_go.go_distance_ft, tora_ft, 0.01) << tora_ft;
    previous_refusal_kt = t.refusal.speed.kt;
    previous_go_kt = t.minimum_go.speed.kt;
  }
}

// At a runway as long as the critical field, the highest speed the stop
// allows and the lowest the go allows meet at the 1973 balanced V1: the
// two searches and the 1973 balancing loop (its 2 ft tolerance, faithful)
// agree.
TEST_F(ToldCard_, AtTheCriticalFieldLengthRefusalSpeedMeetsMinimumGoSpeed) {
  for (const Accuracy mode : {Accuracy::faithful, Accuracy::converged}) {
    const double cfl_ft = card(2500.0, mode).takeoff.critical_field_length.ft;
    const ToldTakeoff t = card(cfl_ft, mode).takeoff;
    EXPECT_NEAR(t.refusal.speed.kt, t.minimum_go.speed.kt, 0.5);
    EXPECT_NEAR(t.refusal.speed.kt, t.critical_engine_failure_speed.kt, 0.5);
    EXPECT_NEAR(t.minimum_go.speed.kt, t.critical_engine_failure_speed.kt, 0.5);
    EXPECT_TRUE(t.critical_field_length_check.fits);
  }
  // Measured: faithful 82.448 / 82.524 kt about 82.493; converged 82.477 / 82.474 about 82.475.
  const double cfl_ft = card(2500.0, Accuracy::converged).takeoff.critical_field_length.ft;
  const ToldTakeoff t = card(cfl_ft, Accuracy::converged).takeoff;
  EXPECT_NEAR(t.refusal.speed.kt, t.minimum_go.speed.kt, 0.01);
}

TEST_F(ToldCard_, TheSampleOn2500And4000Ft) {
  const ToldCard short_runway = card(2500.0);
  ASSERT_EQ(short_runway.status, ToldStatus::ok);
  const ToldTakeoff& s = short_runway.takeoff;
  EXPECT_NEAR(s.critical_field_length.ft, 2405.41, 0.01);  // the 1973 balanced field
  EXPECT_EQ(s.critical_field_length.card_ft, 2410.0);
  EXPECT_NEAR(s.critical_engine_failure_speed.kt, 82.49, 0.005);
  EXPECT_NEAR(s.refusal.speed.kt, 84.40, 0.01);
  EXPECT_NEAR(s.minimum_go.speed.kt, 79.93, 0.01);
  EXPECT_EQ(s.decision.upper_set_by, UpperBound::refusal_speed);
  EXPECT_EQ(s.decision.lower_set_by, LowerBound::minimum_go_speed);
  EXPECT_EQ(s.decision.s1.kt, s.refusal.speed.kt);
  EXPECT_EQ(s.decision.s1.card_kt, 84.0);
  EXPECT_EQ(s.refusal.speed.card_kt, 84.0);
  EXPECT_EQ(s.minimum_go.speed.card_kt, 80.0);
  ASSERT_TRUE(s.acceleration_check);
  EXPECT_EQ(s.acceleration_check->speed_kt, 70.0);  // 84.40 - 10, down to a whole 5 kt

  const ToldCard long_runway = card(4000.0);
  ASSERT_EQ(long_runway.status, ToldStatus::ok);
  const ToldTakeoff& l = long_runway.takeoff;
  EXPECT_EQ(l.refusal.status, RefusalStatus::above_liftoff_speed);
  EXPECT_EQ(l.minimum_go.status, GoStatus::from_brake_release);  // engine out from rest: 3,385.9 ft
  EXPECT_NEAR(l.minimum_go.go_distance_ft, 3385.9, 0.1);
  EXPECT_EQ(l.decision.lower_set_by, LowerBound::vmcg);
  EXPECT_EQ(l.decision.upper_set_by, UpperBound::rotation_speed);
  EXPECT_EQ(l.decision.s1.kt, l.rotation_speed.kt);
  EXPECT_EQ(l.acceleration_check->speed_kt, 75.0);
  // The engine out from S1 lifts off within the runway, but the sample at
  // this weight cannot climb with it (-440 ft/min): no reference zero.
  ASSERT_TRUE(l.engine_out_to_liftoff);
  EXPECT_LT(l.engine_out_to_liftoff->ft, 4000.0);
  EXPECT_FALSE(l.reference_zero);
  EXPECT_NEAR(l.engine_out_climb.climb_rate_fpm, -440.0, 1.0);
  EXPECT_FALSE(l.engine_out_climb.climbs);
  EXPECT_TRUE(l.all_engines_reached_screen);
  EXPECT_GT(l.all_engines_to_screen.ft, l.all_engines_ground_run.ft);
}

// The acceleration check distance, read into the 1973 run's own time
// history of the all-engines ground run, gives the check speed.
TEST_F(ToldCard_, TheAccelerationCheckDistanceGivesTheCheckSpeedInATimeHistory) {
  SolveOptions with_history;
  with_history.record_history = true;
  const TakeoffResult run = solve_takeoff(*aircraft, sample_on_runway(2500.0), rules.takeoff, with_history);
  for (double tora_ft : {2500.0, 4000.0}) {
    const ToldTakeoff t = card(tora_ft).takeoff;
    ASSERT_TRUE(t.acceleration_check);
    const AccelerationCheck& check = *t.acceleration_check;
    EXPECT_LE(check.speed_kt, t.decision.s1.kt - 10.0);
    EXPECT_GT(check.speed_kt, t.decision.s1.kt - 15.0);
    EXPECT_EQ(std::fmod(check.speed_kt, 5.0), 0.0);
    EXPECT_GE(check.distance.card_ft, check.distance.ft);
    // Segment 10: all engines from rest to V1, 1 s steps.
    const HistoryRow* before = nullptr;
    double speed_kt = -1;
    for (const HistoryRow& row : run.history) {
      if (row.segment != 10) continue;
      if (before && before->distance_ft <= check.distance.ft && row.distance_ft >= check.distance.ft) {
        const double f = (check.distance.ft - before->distance_ft) / (row.distance_ft - before->distance_ft);
        speed_kt = before->airspeed_kt + f * (row.airspeed_kt - before->airspeed_kt);
        EXPECT_NEAR(check.time_s, before->time_s + f * (row.time_s - before->time_s), 0.05);
      }
      before = &row;
    }
    EXPECT_NEAR(speed_kt, check.speed_kt, 0.5) << tora_ft;
  }
}

TEST_F(ToldCard_, ARunwayShorterThanTheCriticalFieldHasNoDecisionSpeed) {
  const ToldCard k = card(2200.0);
  EXPECT_EQ(k.status, ToldStatus::no_decision_speed);
  const ToldTakeoff& t = k.takeoff;
  EXPECT_FALSE(t.critical_field_length_check.fits);
  EXPECT_GT(t.minimum_go.speed.kt, t.refusal.speed.kt);
  EXPECT_EQ(t.decision.status, DecisionStatus::none);
  EXPECT_DOUBLE_EQ(t.decision.shortfall_kt, t.minimum_go.speed.kt - t.refusal.speed.kt);
  EXPECT_NEAR(t.decision.shortfall_kt, 9.16, 0.01);  // 87.21 - 78.04 kt
  EXPECT_EQ(t.decision.s1.kt, 0.0);
  EXPECT_FALSE(t.acceleration_check);
  EXPECT_FALSE(t.engine_out_to_liftoff);

  // Shorter still, the go does not fit even with the engine failing at VR.
  const ToldTakeoff shorter = card(2000.0).takeoff;
  EXPECT_EQ(shorter.minimum_go.status, GoStatus::above_rotation_speed);
  EXPECT_GT(shorter.minimum_go.go_distance_ft, 2000.0);
  EXPECT_EQ(shorter.decision.status, DecisionStatus::no_go_speed);
  EXPECT_NEAR(shorter.decision.shortfall_kt, shorter.rotation_speed.kt - shorter.refusal.speed.kt, 1e-9);
}

TEST_F(ToldCard_, TheGoToTheScreenNeedsTheClimb) {
  ToldRules to_screen = rules;
  to_screen.go_to_screen = true;
  // At 135,000 lb the sample cannot climb with an engine out.
  const ToldCard heavy = solve_told(*aircraft, sample_on_runway(3000.0), to_screen);
  EXPECT_EQ(heavy.takeoff.minimum_go.status, GoStatus::screen_not_reached);
  EXPECT_EQ(heavy.takeoff.decision.status, DecisionStatus::no_go_speed);
  EXPECT_EQ(heavy.status, ToldStatus::no_decision_speed);
  // At 110,000 lb it climbs; the go to 50 ft needs a later failure than the go to liftoff.
  Conditions light = sample_on_runway(3500.0);
  light.weight_lb = 110000;
  const ToldCard to_liftoff = solve_told(*aircraft, light, rules);
  const ToldCard over_screen = solve_told(*aircraft, light, to_screen);
  ASSERT_EQ(over_screen.takeoff.minimum_go.status, GoStatus::found);
  EXPECT_TRUE(over_screen.takeoff.minimum_go.to_screen);
  EXPECT_NEAR(over_screen.takeoff.minimum_go.go_distance_ft, 3500.0, 0.01);
  EXPECT_GT(over_screen.takeoff.minimum_go.speed.kt, to_liftoff.takeoff.minimum_go.speed.kt);
  ASSERT_TRUE(over_screen.takeoff.reference_zero);
  EXPECT_LE(over_screen.takeoff.reference_zero->ft, 3500.0);
  EXPECT_GT(over_screen.takeoff.engine_out_climb.gradient_percent, 0.0);
}

TEST_F(ToldCard_, TheLandingAgainstTheLandingDistanceAvailable) {
  const ToldCard k = card(2500.0);
  ASSERT_TRUE(k.landing);
  const ToldLanding& l = *k.landing;
  const LandingResult run = solve_landing(*aircraft, sample_on_runway(2500.0), *rules.landing);
  EXPECT_EQ(l.status, LandingStatus::ok);
  EXPECT_EQ(l.total_distance.ft, run.total_distance_ft);  // 1,293.6 ft
  EXPECT_EQ(l.approach_speed.kt, run.approach_speed_kt);
  EXPECT_EQ(l.touchdown_speed.kt, run.approach_speed_kt);
  EXPECT_DOUBLE_EQ(l.air_distance.ft + l.ground_distance.ft, l.total_distance.ft);
  EXPECT_FALSE(l.against_declared_lda);
  EXPECT_EQ(l.total_check.available_ft, 2500.0);  // no LDA: the TORA
  EXPECT_TRUE(l.total_check.fits);

  Conditions c = sample_on_runway(2500.0);
  c.runway->distances.landing_distance_available_ft = 1200.0;
  ToldRules lighter = rules;
  lighter.landing_weight_lb = 100000;
  const ToldCard declared = solve_told(*aircraft, c, lighter);
  ASSERT_TRUE(declared.landing);
  EXPECT_TRUE(declared.landing->against_declared_lda);
  EXPECT_EQ(declared.landing->weight_lb, 100000);
  EXPECT_LT(declared.landing->total_distance.ft, l.total_distance.ft);
  EXPECT_EQ(declared.landing->total_check.fits, declared.landing->total_distance.ft <= 1200.0);
}

TEST_F(ToldCard_, TheTireSpeedIsTheHighestLiftoffGroundSpeed) {
  AircraftDefinition d = reference::sample_aircraft();
  d.brakes_and_tires = BrakesAndTires{std::nullopt, std::nullopt, 95.0};
  const auto limited = Aircraft::build(d);
  Conditions c = sample_on_runway(2500.0);
  const ToldTakeoff calm = solve_told(*limited, c, rules).takeoff;
  ASSERT_TRUE(calm.tire_speed);
  EXPECT_GE(calm.tire_speed->ground_speed_kt, calm.liftoff_speed.kt);
  EXPECT_FALSE(calm.tire_speed->within);  // the all-engines liftoff at 95.65 kt
  c.headwind_kt = 10.0;
  const ToldTakeoff headwind = solve_told(*limited, c, rules).takeoff;
  EXPECT_LT(headwind.tire_speed->ground_speed_kt, calm.tire_speed->ground_speed_kt - 9.0);
  EXPECT_TRUE(headwind.tire_speed->within);
  EXPECT_FALSE(solve_told(*aircraft, sample_on_runway(2500.0), rules).takeoff.tire_speed);
}

}  // namespace
