// Runway slope: the weight's component along the runway enters every ground
// segment, and the normal load that sets the friction takes the cosine.
#include <gtest/gtest.h>

#include <cmath>

#include "environment.hpp"
#include "equations_of_motion.hpp"
#include "executive.hpp"
#include "integration.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

class Slope : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions sample = reference::sample_conditions();
  TakeoffRules takeoff_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();

  Conditions on_slope(double percent) const {
    Conditions c = sample;
    c.runway = Runway{};
    c.runway->slope_percent = percent;
    return c;
  }
};

// The level ground run from rest (the listing's segment 10) is integrated;
// at every step the same state is evaluated level and on a 1 % uphill, so
// that thrust and aerodynamics are the same and only the weight's
// components differ.
TEST_F(Slope, OnePercentUphillChangesTheGroundAccelerationByTheWeightComponentAtEveryStep) {
  const RunEnvironment env =
      resolve_environment(*aircraft, sample, RuleSet::milstol_1973, std::nullopt, takeoff_rules.braking_friction);
  const AircraftDefinition& d = aircraft->definition();
  Model level(*aircraft, d.takeoff_limits, takeoff_rules.flap_deg, env.conditions.atmosphere);
  Model uphill(*aircraft, d.takeoff_limits, takeoff_rules.flap_deg, env.conditions.atmosphere);
  const double theta = std::atan(0.01);
  uphill.set_runway(theta, env.braking);
  FlightState s = start_run(level, env);
  s.step_s = 1.0;
  s.throttle = 1.0;
  s.engine_mode = 0;
  s.friction = takeoff_rules.rolling_friction;
  s.xe_dot = s.headwind_fps;
  s.integrate = Integrate::speed_distance;
  s.gill_pass = 1;
  const double g = constants::gravity_fps2;
  int steps = 0;
  while (s.airspeed_fps < 150.0) {
    integration_step(level, s, EomMode::ground);
    for (double friction : {takeoff_rules.rolling_friction, 0.0}) {
      FlightState a = s, b = s;
      a.friction = b.friction = friction;
      evaluate_at_state(level, a, EomMode::ground);
      evaluate_at_state(uphill, b, EomMode::ground);
      ASSERT_EQ(a.gross_thrust_lb, b.gross_thrust_lb);
      ASSERT_EQ(a.drag_lb, b.drag_lb);
      ASSERT_EQ(a.lift_lb, b.lift_lb);
      ASSERT_LT(a.excess_lift_lb, 0.0);  // on the ground
      // The friction acts on a normal load W cos(theta) instead of W.
      const double expected = -g * std::sin(theta) + friction * g * (1.0 - std::cos(theta));
      EXPECT_NEAR(b.at_fps2 - a.at_fps2, expected, 1e-12) << "step " << steps << ", friction " << friction;
      EXPECT_NEAR(b.an_fps2 - a.an_fps2, g * (1.0 - std::cos(theta)), 1e-12);
    }
    ++steps;
  }
  EXPECT_GT(steps, 15);
  EXPECT_NEAR(g * std::sin(theta), 0.32172, 1e-5);  // the size of the change, ft/s^2
}

TEST_F(Slope, ALevelRunwayGivenExplicitlyIsThe1973Runway) {
  const TakeoffResult level = solve_takeoff(*aircraft, on_slope(0.0), takeoff_rules);
  const TakeoffResult plain = solve_takeoff(*aircraft, sample, takeoff_rules);
  EXPECT_EQ(level.balanced_field_length_ft, plain.balanced_field_length_ft);
  EXPECT_EQ(level.v1_kt, plain.v1_kt);
  EXPECT_EQ(solve_landing(*aircraft, on_slope(0.0), landing_rules).total_distance_ft,
            solve_landing(*aircraft, sample, landing_rules).total_distance_ft);
}

TEST_F(Slope, TheFieldLengthGrowsMonotonicallyWithUphillSlope) {
  for (const Accuracy mode : {Accuracy::faithful, Accuracy::converged}) {
    SolveOptions o;
    o.accuracy.mode = mode;
    double previous = 0;
    for (double percent : {-3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0}) {
      const TakeoffResult r = solve_takeoff(*aircraft, on_slope(percent), takeoff_rules, o);
      ASSERT_TRUE(r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg)
          << percent << " " << to_string(r.status);
      EXPECT_GT(r.balanced_field_length_ft, previous) << percent;
      previous = r.balanced_field_length_ft;
    }
  }
}

TEST_F(Slope, UphillShortensTheGroundRollsWhereTheAircraftDecelerates) {
  // The landing: a steeper closure with the surface and a roll against the slope.
  // The roll alone is compared in converged mode: the faithful roll's
  // switch times move by a 0.2 s step with the nosedown time (docs/method.md).
  SolveOptions converged;
  converged.accuracy.mode = Accuracy::converged;
  double previous_total = 1e9, previous_air = 1e9, previous_roll = 1e9;
  for (double percent : {-2.0, -1.0, 0.0, 1.0, 2.0}) {
    const LandingResult r = solve_landing(*aircraft, on_slope(percent), landing_rules);
    const LandingResult exact = solve_landing(*aircraft, on_slope(percent), landing_rules, converged);
    ASSERT_EQ(r.status, LandingStatus::ok) << percent;
    ASSERT_EQ(exact.status, LandingStatus::ok) << percent;
    EXPECT_LT(r.total_distance_ft, previous_total) << percent;
    EXPECT_LT(r.air_distance_ft, previous_air) << percent;
    EXPECT_LT(exact.ground_distance_ft, previous_roll) << percent;
    previous_total = r.total_distance_ft;
    previous_air = r.air_distance_ft;
    previous_roll = exact.ground_distance_ft;
  }
  // The aborted takeoff from the same V1 stops shorter uphill: compare the
  // stop from V1 per unit of V1^2 so that the balance's V1 shift drops out.
  const TakeoffResult down = solve_takeoff(*aircraft, on_slope(-2.0), takeoff_rules);
  const TakeoffResult up = solve_takeoff(*aircraft, on_slope(2.0), takeoff_rules);
  EXPECT_LT(up.stop_from_v1_ft / (up.v1_kt * up.v1_kt), down.stop_from_v1_ft / (down.v1_kt * down.v1_kt));
}

}  // namespace
