// The far-25 takeoff: accelerate-stop (FAR 25.109), takeoff distance and
// run (25.113), the V1 range of an unbalanced field, VR by 25.107(e), the
// second segment (25.121(b)), V2's margins and the wind factors (25.105(d)).
#include <gtest/gtest.h>

#include <cmath>

#include "milstol/atmosphere.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "random_cases.hpp"

using namespace milstol;

namespace {

class Far25Takeoff_ : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  // The sample's runway and day at 110,000 lb, which climbs with an engine
  // out (at 135,000 lb it cannot: its R/C at liftoff is -440 ft/min).
  Conditions light = [] {
    Conditions c = reference::sample_conditions();
    c.weight_lb = 110000;
    return c;
  }();
  TakeoffRules far = [] {
    TakeoffRules r = reference::sample_takeoff_rules();
    r.standard = RuleSet::far_25;
    return r;
  }();

  TakeoffResult solve(const Conditions& c, const TakeoffRules& r, Accuracy mode = Accuracy::faithful) {
    SolveOptions o;
    o.accuracy.mode = mode;
    const TakeoffResult t = solve_takeoff(*aircraft, c, r, o);
    EXPECT_TRUE(t.far25);
    return t;
  }
  Conditions with_runway(double tora_ft, double stopway_ft, double clearway_ft) const {
    Conditions c = light;
    c.runway = Runway{};
    c.runway->distances.takeoff_run_available_ft = tora_ft;
    c.runway->distances.stopway_ft = stopway_ft;
    c.runway->distances.clearway_ft = clearway_ft;
    return c;
  }
};

TEST_F(Far25Takeoff_, TakeoffDistanceIsTheLargerOfEngineOutAndAllEnginesTimes115) {
  for (const Accuracy mode : {Accuracy::faithful, Accuracy::converged}) {
    const TakeoffResult t = solve(light, far, mode);
    ASSERT_EQ(t.status, TakeoffStatus::balanced);
    const Far25Takeoff& f = *t.far25;
    ASSERT_TRUE(t.all_engines_path->reached_screen && t.engine_out_path->reached_screen);
    EXPECT_EQ(t.all_engines_path->screen.height_ft, 35.0);
    EXPECT_EQ(f.screen_height_ft, 35.0);
    EXPECT_DOUBLE_EQ(f.takeoff_distance_all_engines_ft, 1.15 * t.all_engines_path->screen.distance_ft);
    EXPECT_EQ(f.takeoff_distance_engine_out_ft, t.engine_out_path->screen.distance_ft);
    EXPECT_GE(f.takeoff_distance_ft, 1.15 * t.all_engines_path->screen.distance_ft);
    EXPECT_GE(f.takeoff_distance_ft, t.engine_out_path->screen.distance_ft);
    EXPECT_EQ(f.takeoff_distance_ft, std::max(f.takeoff_distance_engine_out_ft, f.takeoff_distance_all_engines_ft));
    // Without a clearway the takeoff run is the takeoff distance (25.113(c)).
    EXPECT_EQ(f.takeoff_run_ft, f.takeoff_distance_ft);
    // The all-engines takeoff is reported on its own: rest to VR, liftoff, 35 ft.
    const TakeoffPath& ae = *t.all_engines_path;
    EXPECT_FALSE(ae.engine_out);
    EXPECT_EQ(ae.vr_kt, t.vr_kt);
    EXPECT_GT(ae.liftoff_speed_kt, ae.vr_kt);
    EXPECT_GT(ae.screen.distance_ft, ae.liftoff_distance_ft);
    EXPECT_GT(ae.screen.time_s, ae.liftoff_time_s);
    EXPECT_LT(ae.screen.distance_ft, t.engine_out_path->screen.distance_ft);
  }
}

TEST_F(Far25Takeoff_, AccelerateStopIsTheLargerOfItsTwoCasesEachWithTwoSecondsAtV1) {
  const TakeoffResult t = solve(light, far);
  const Far25Takeoff& f = *t.far25;
  EXPECT_GE(f.accelerate_stop_distance_ft, f.accelerate_stop_engine_out_ft);
  EXPECT_GE(f.accelerate_stop_distance_ft, f.accelerate_stop_all_engines_ft);
  EXPECT_EQ(f.accelerate_stop_distance_ft, std::max(f.accelerate_stop_engine_out_ft, f.accelerate_stop_all_engines_ft));
  // 25.109(a): rest to V1 with all engines, V1 to rest, and 2 s at V1 (no wind here: ground speed = V1).
  EXPECT_NEAR(f.v1_credit_ft, 2.0 * t.v1_kt * constants::fps_per_knot, 1e-9);
  EXPECT_NEAR(f.accelerate_stop_engine_out_ft, t.ground_run_to_v1_ft + f.stop_engine_out_ft + f.v1_credit_ft, 1e-9);
  EXPECT_NEAR(f.accelerate_stop_all_engines_ft, t.ground_run_to_v1_ft + f.stop_all_engines_ft + f.v1_credit_ft, 1e-9);
  // All engines keep more thrust through the reaction time and at idle.
  EXPECT_GT(f.stop_all_engines_ft, f.stop_engine_out_ft);
  EXPECT_FALSE(f.reverse_thrust_credited);  // dry: 25.109(e)
}

TEST_F(Far25Takeoff_, WithoutStopwayOrClearwayTheFieldIsBalanced) {
  for (const Accuracy mode : {Accuracy::faithful, Accuracy::converged}) {
    const TakeoffResult t = solve(light, far, mode);
    const Far25Takeoff& f = *t.far25;
    ASSERT_EQ(f.v1_bound, V1Bound::none);
    const double tolerance_ft = mode == Accuracy::faithful ? 0.1 : 0.01;
    EXPECT_NEAR(f.accelerate_stop_distance_ft, f.takeoff_distance_ft, tolerance_ft);
    EXPECT_EQ(f.balanced_v1_kt, f.v1_kt);
    EXPECT_NEAR(t.balanced_field_length_ft, f.balanced_field_length_ft, 1e-9);
    EXPECT_GE(t.v1_kt, t.vmcg_kt);
    EXPECT_LE(t.v1_kt, t.vr_kt);
  }
}

TEST_F(Far25Takeoff_, TheUnbalancedV1RangeWidensWithStopway) {
  double previous_width = -1, lowest = 0;
  for (double stopway_ft : {0.0, 30.0, 60.0, 90.0}) {
    const TakeoffResult t = solve(with_runway(2800.0, stopway_ft, 0.0), far);
    const Far25Takeoff& f = *t.far25;
    ASSERT_TRUE(f.v1_range);
    const V1Range& r = *f.v1_range;
    ASSERT_TRUE(r.exists) << stopway_ft;
    ASSERT_EQ(r.highest_set_by, "accelerate_stop") << stopway_ft;
    EXPECT_GT(r.highest_kt - r.lowest_kt, previous_width) << stopway_ft;
    if (previous_width >= 0) {
      EXPECT_NEAR(r.lowest_kt, lowest, 1e-6);  // the takeoff side does not change
    }
    previous_width = r.highest_kt - r.lowest_kt;
    lowest = r.lowest_kt;
    // At both ends of the range the takeoff fits (within the search's 0.1 ft).
    TakeoffRules at_end = far;
    for (const V1Choice choice : {V1Choice::lowest, V1Choice::highest}) {
      at_end.v1.choice = choice;
      const TakeoffResult end = solve(with_runway(2800.0, stopway_ft, 0.0), at_end);
      ASSERT_TRUE(end.far25);
      const Far25Takeoff& g = *end.far25;
      EXPECT_EQ(g.v1_kt, choice == V1Choice::lowest ? r.lowest_kt : r.highest_kt);
      EXPECT_LE(g.takeoff_distance_ft, g.takeoff_distance->available_ft + 0.1);
      EXPECT_LE(g.accelerate_stop_distance_ft, g.accelerate_stop->available_ft + 0.1);
      EXPECT_NEAR(choice == V1Choice::lowest ? g.takeoff_distance_ft : g.accelerate_stop_distance_ft,
                  choice == V1Choice::lowest ? g.takeoff_distance->available_ft : g.accelerate_stop->available_ft, 0.1);
    }
  }
}

TEST_F(Far25Takeoff_, AClearwayLowersTheLowestV1AndTheTakeoffRunEndsMidwayToTheScreen) {
  const TakeoffResult none = solve(with_runway(2700.0, 200.0, 0.0), far);
  const TakeoffResult clear = solve(with_runway(2700.0, 200.0, 300.0), far);
  ASSERT_TRUE(none.far25->v1_range && clear.far25->v1_range);
  EXPECT_LT(clear.far25->v1_range->lowest_kt, none.far25->v1_range->lowest_kt);
  const Far25Takeoff& f = *clear.far25;
  const TakeoffPath& eo = *clear.engine_out_path;
  // 25.113(c)(1): midway between liftoff and 35 ft, engine out; 1.15 x the same with all engines.
  EXPECT_NEAR(f.takeoff_run_engine_out_ft, 0.5 * (eo.liftoff_distance_ft + eo.screen.distance_ft), 1e-9);
  const TakeoffPath& ae = *clear.all_engines_path;
  EXPECT_NEAR(f.takeoff_run_all_engines_ft, 1.15 * 0.5 * (ae.liftoff_distance_ft + ae.screen.distance_ft), 1e-9);
  EXPECT_LT(f.takeoff_run_ft, f.takeoff_distance_ft);
  EXPECT_EQ(f.takeoff_run->available_ft, 2700.0);
  EXPECT_EQ(f.takeoff_distance->available_ft, 3000.0);
  EXPECT_EQ(f.accelerate_stop->available_ft, 2900.0);
}

TEST_F(Far25Takeoff_, WetRunwayTakesA15FootScreenAndCreditsReverseThrust) {
  Conditions wet = light;
  wet.runway = Runway{};
  wet.runway->surface = Surface{};
  wet.runway->surface->condition = SurfaceCondition::wet;
  const TakeoffResult w = solve(wet, far);
  const TakeoffResult d = solve(light, far);
  const Far25Takeoff& f = *w.far25;
  EXPECT_EQ(f.screen_height_ft, 15.0);
  EXPECT_TRUE(f.reverse_thrust_credited);
  ASSERT_TRUE(w.engine_out_path->at_35_ft);  // V2 is read at 35 ft
  EXPECT_EQ(w.engine_out_path->screen.height_ft, 15.0);
  EXPECT_EQ(f.v2.speed_kt, w.engine_out_path->at_35_ft->airspeed_kt);
  EXPECT_EQ(f.takeoff_distance_engine_out_ft, w.engine_out_path->screen.distance_ft);
  // The all-engines term stays at 35 ft (25.113(b)(1), (a)(2)).
  EXPECT_EQ(w.all_engines_path->screen.height_ft, 35.0);
  EXPECT_TRUE(w.runway && w.runway->wet);
  // 25.113(b)(1) and 25.109(b)(1): at least the dry runway's distances.
  ASSERT_TRUE(f.dry_runway_takeoff_distance_ft);
  EXPECT_NEAR(*f.dry_runway_takeoff_distance_ft, d.far25->takeoff_distance_ft, 1e-9);
  EXPECT_GE(f.takeoff_distance_ft, *f.dry_runway_takeoff_distance_ft);
  EXPECT_FALSE(d.far25->dry_runway_takeoff_distance_ft);
}

TEST_F(Far25Takeoff_, AWetRunwayThatBrakesPoorlyLowersTheBalancedV1) {
  // On-off anti-skid: 0.30 of FAR 25.109(c)(1)'s coefficient.
  AircraftDefinition on_off = reference::sample_aircraft();
  on_off.surface_friction = SurfaceFrictionData{};
  on_off.surface_friction->antiskid = AntiskidSystem::on_off;
  const auto poor = Aircraft::build(on_off);
  Conditions wet = light;
  wet.runway = Runway{};
  wet.runway->surface = Surface{};
  wet.runway->surface->condition = SurfaceCondition::wet;
  const TakeoffResult w = solve_takeoff(*poor, wet, far);
  const TakeoffResult d = solve_takeoff(*poor, light, far);
  ASSERT_TRUE(w.far25 && d.far25);
  // The longer wet stop balances at a lower V1 (measured 86.08 against 87.06 kt) ...
  EXPECT_LT(w.far25->v1_kt, d.far25->v1_kt - 0.5);
  EXPECT_GT(w.far25->stop_engine_out_ft, d.far25->stop_engine_out_ft * (w.v1_kt / d.v1_kt) * (w.v1_kt / d.v1_kt));
  // ... where the 15 ft engine-out distance is well inside the dry runway's
  // takeoff distance, which then sets the wet one (25.113(b)(1)).
  EXPECT_LT(w.far25->takeoff_distance_engine_out_ft, *w.far25->dry_runway_takeoff_distance_ft);
  EXPECT_EQ(w.far25->takeoff_distance_ft, *w.far25->dry_runway_takeoff_distance_ft);
  EXPECT_GE(w.far25->balanced_field_length_ft, d.far25->balanced_field_length_ft - 2.0);
}

TEST_F(Far25Takeoff_, RotationSpeedAsASpeedOrARatioAndRaisedTo105Vmca) {
  TakeoffRules r = far;
  r.rotation_speed = RotationSpeed{RotationReference::speed, 95.0};
  EXPECT_NEAR(solve(light, r).vr_kt, 95.0, 1e-12);
  r.rotation_speed = RotationSpeed{RotationReference::vmca, 1.1};
  EXPECT_NEAR(solve(light, r).vr_kt, 1.1 * 85.0, 1e-9);
  r.rotation_speed = RotationSpeed{RotationReference::stall_speed, 1.4};
  const TakeoffResult by_stall = solve(light, r);
  EXPECT_NEAR(by_stall.vr_kt, 1.4 * by_stall.vstall_kt, 1e-9);
  r.rotation_speed = RotationSpeed{RotationReference::speed, 80.0};  // below 1.05 x 85
  const TakeoffResult raised = solve(light, r);
  EXPECT_NEAR(raised.vr_kt, 1.05 * 85.0, 1e-9);
  bool warned = false;
  for (const Warning& w : raised.warnings) warned = warned || w.code == "VR_RAISED";
  EXPECT_TRUE(warned);
  // A later VR: a later liftoff, a higher liftoff speed.
  r.rotation_speed = RotationSpeed{RotationReference::speed, 100.0};
  const TakeoffResult late = solve(light, r);
  EXPECT_GT(late.all_engines_path->liftoff_distance_ft, raised.all_engines_path->liftoff_distance_ft);
  EXPECT_GT(late.all_engines_path->liftoff_speed_kt, raised.all_engines_path->liftoff_speed_kt);
}

TEST_F(Far25Takeoff_, AGivenV1IsUsedAndHeldWithinVmcgAndVr) {
  TakeoffRules r = far;
  r.v1 = {V1Choice::given, 80.0};
  const TakeoffResult t = solve(light, r);
  EXPECT_NEAR(t.v1_kt, 80.0, 1e-12);
  EXPECT_NEAR(t.ground_run_to_v1_ft + t.far25->stop_engine_out_ft + t.far25->v1_credit_ft,
              t.far25->accelerate_stop_engine_out_ft, 1e-9);
  r.v1 = {V1Choice::given, 120.0};
  const TakeoffResult above = solve(light, r);
  EXPECT_EQ(above.v1_kt, above.vr_kt);
  EXPECT_EQ(above.far25->v1_bound, V1Bound::vr);
}

TEST_F(Far25Takeoff_, SecondSegmentAndV2Margins) {
  const TakeoffResult t = solve(light, far);
  const Far25Takeoff& f = *t.far25;
  EXPECT_EQ(f.second_segment.required_percent, 3.0);  // four engines: 25.121(b)(1)(iii)
  EXPECT_EQ(f.second_segment.speed_kt, t.engine_out_path->screen.airspeed_kt);
  EXPECT_GT(f.second_segment.gradient_percent, 0.0);
  EXPECT_EQ(f.second_segment.meets, f.second_segment.gradient_percent >= 3.0);
  // The gradient falls with weight.
  Conditions heavier = light;
  heavier.weight_lb = 118000;
  EXPECT_LT(solve(heavier, far).far25->second_segment.gradient_percent, f.second_segment.gradient_percent);
  // V2 against 1.13 VSR and 1.10 VMCA (25.107(b), (c)).
  EXPECT_EQ(f.v2.vmc_kt, 85.0);
  EXPECT_NEAR(f.v2.minimum_kt, std::max(1.13 * f.v2.reference_stall_speed_kt, 1.10 * 85.0), 1e-12);
  EXPECT_EQ(f.v2.meets_vmc_margin, f.v2.speed_kt >= 93.5);
  // VSR is the power-off stall: above the engine-out power-on one of this powered-lift aircraft.
  EXPECT_GT(f.v2.reference_stall_speed_kt, t.vstall_kt);
}

TEST_F(Far25Takeoff_, TheWindIsFactoredByHalfAHeadwindAndOneAndAHalfTailwinds) {
  // The same pieces under both sets: the all-engines path through the same
  // VR. A 20 kt headwind under far-25 is a 10 kt one under milstol-1973.
  Conditions head20 = light, head10 = light;
  head20.headwind_kt = 20;
  head10.headwind_kt = 10;
  // VMCA 0 (the stall sets the liftoff speed), so that 1.05 VMCA does not raise the 1973 VR.
  TakeoffRules military = reference::sample_takeoff_rules();
  military.vmca_kt = 0;
  military.vmcg_kt = 40;
  military.screen_height_ft = 35.0;
  const TakeoffResult m = solve_takeoff(*aircraft, head10, military);
  TakeoffRules civil = far;
  civil.vmca_kt = 0;
  civil.vmcg_kt = 40;
  civil.rotation_speed = RotationSpeed{RotationReference::speed, m.vr_kt};
  const TakeoffResult c = solve(head20, civil);
  ASSERT_TRUE(c.runway && m.all_engines_path && c.all_engines_path);
  EXPECT_EQ(c.runway->headwind_used_kt, 10.0);
  EXPECT_NEAR(c.all_engines_path->screen.distance_ft, m.all_engines_path->screen.distance_ft, 1e-6);
  EXPECT_NEAR(c.all_engines_path->liftoff_distance_ft, m.all_engines_path->liftoff_distance_ft, 1e-6);
  // A tailwind counts 150 %.
  Conditions tail = light;
  tail.runway = Runway{};
  tail.runway->heading_deg = 90;
  tail.wind = Wind{270.0, 4.0};
  EXPECT_DOUBLE_EQ(solve(tail, far).runway->headwind_used_kt, -6.0);
  // The headwind's effect on the field length is about half the military set's.
  const double far_gain = solve(light, far).far25->takeoff_distance_ft - solve(head20, far).far25->takeoff_distance_ft;
  TakeoffRules unfactored_military = military;
  const double military_gain = solve_takeoff(*aircraft, light, unfactored_military).all_engines_path->screen.distance_ft -
                               solve_takeoff(*aircraft, head20, unfactored_military).all_engines_path->screen.distance_ft;
  EXPECT_GT(far_gain, 0.0);
  EXPECT_GT(military_gain, far_gain);
}

TEST_F(Far25Takeoff_, AnAircraftThatCannotClimbEngineOutHasNoTakeoffDistance) {
  const TakeoffResult t = solve(reference::sample_conditions(), far);  // 135,000 lb
  EXPECT_EQ(t.status, TakeoffStatus::screen_not_reached);
  EXPECT_FALSE(t.engine_out_path->reached_screen);
  EXPECT_EQ(t.far25->takeoff_distance_ft, 0.0);
  EXPECT_FALSE(t.far25->second_segment.meets);
  EXPECT_TRUE(std::isfinite(t.balanced_field_length_ft));
}

}  // namespace

namespace {

// Over seeded random cases of the sample: every far-25 answer is one of the
// three outcomes, its V1 lies within VMCG and VR, an interior balance closes
// to 0.1 ft, and no figure is infinite or NaN.
TEST(Far25TakeoffProperties, RandomCasesKeepTheInvariants) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules far = reference::sample_takeoff_rules();
  far.standard = RuleSet::far_25;
  fixtures::Draw draw(25);
  int balanced = 0;
  for (int i = 0; i < 40; ++i) {
    Conditions c = fixtures::random_conditions(draw);
    c.weight_lb = draw(90000, 130000);
    const TakeoffResult t = solve_takeoff(*aircraft, c, far);
    ASSERT_TRUE(t.far25) << i;
    const Far25Takeoff& f = *t.far25;
    EXPECT_TRUE(t.status == TakeoffStatus::balanced || t.status == TakeoffStatus::balanced_at_vmcg ||
                t.status == TakeoffStatus::screen_not_reached)
        << i << " " << to_string(t.status);
    for (double x : {t.balanced_field_length_ft, f.takeoff_distance_ft, f.accelerate_stop_distance_ft, t.v1_kt,
                     f.second_segment.gradient_percent})
      EXPECT_TRUE(std::isfinite(x)) << i;
    EXPECT_GE(t.v1_kt, t.vmcg_kt - 1e-9) << i;
    EXPECT_LE(t.v1_kt, t.vr_kt + 1e-9) << i;
    if (t.status == TakeoffStatus::balanced && f.v1_bound == V1Bound::none) {
      ++balanced;
      EXPECT_NEAR(f.accelerate_stop_distance_ft, f.takeoff_distance_ft, 0.1) << i;
      EXPECT_GE(f.takeoff_distance_ft, f.takeoff_distance_all_engines_ft);
    }
  }
  EXPECT_GT(balanced, 10);  // measured 17 interior, 12 at VR, 11 that cannot climb out
}

}  // namespace
