// The count of equation-of-motion evaluations a run reports: what the
// benchmarks divide their time by (docs/performance.md, "Solver floor").
#include <gtest/gtest.h>

#include "equations_of_motion.hpp"
#include "flight_state.hpp"
#include "integration.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "test_aircraft.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

FlightState rolling(const Model& m, double speed_fps) {
  FlightState s;
  set_altitude(m, s, 0.0);
  s.weight_lb = 135000;
  s.engines_operating = 4;
  s.engine_mode = 0;
  s.throttle = 1.0;
  s.friction = 0.1;
  s.airspeed_fps = s.xe_dot = speed_fps;
  s.qs_lb = half_rho_s(m, s) * speed_fps * speed_fps;
  return s;
}

int integration_steps(const std::vector<HistoryRow>& history) {
  int steps = 0;
  for (const HistoryRow& r : history) steps += r.integration_step ? 1 : 0;
  return steps;
}

TEST(EvaluationCount, OneForAnEvaluationFourForAGillStep) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const Model m(*aircraft, aircraft->definition().takeoff_limits, 25.0, {});
  FlightState s = rolling(m, 120.0);
  equations_of_motion(m, s, EomMode::ground);
  EXPECT_EQ(s.equation_evaluations, 1);
  s.step_s = 0.5;
  s.gill_pass = 1;
  integration_step(m, s, EomMode::ground);
  EXPECT_EQ(s.equation_evaluations, 5);
  integration_step(m, s, EomMode::ground);
  EXPECT_EQ(s.equation_evaluations, 9);
}

// A trim evaluates the unperturbed point, then each unknown perturbed, per
// Newton step, and stops at an unperturbed point within tolerance.
TEST(EvaluationCount, ATrimCountsEveryPointItEvaluates) {
  const auto linear = Aircraft::build(fixtures::linear_lift_aircraft());
  const Model one(*linear, linear->definition().takeoff_limits, 20.0, {});
  FlightState s = rolling(one, 160.0);
  s.weight_lb = 100000;
  s.gn = 1.0;
  equations_of_motion(one, s, EomMode::solve_alpha_tangential);
  EXPECT_GE(s.equation_evaluations, 3);  // the start is not trimmed: at least one Newton step
  EXPECT_EQ((s.equation_evaluations - 1) % 2, 0) << s.equation_evaluations;

  const auto sample = Aircraft::build(reference::sample_aircraft());
  const Model two(*sample, sample->definition().landing_limits, 50.0, {DayType::hot});
  FlightState g = rolling(two, 78.047 * constants::fps_per_knot);
  g.friction = 0.0;
  g.gamma_rad = -5.226 * constants::radians_per_degree;
  g.gn = 1.0;
  g.gt = 0.0;
  equations_of_motion(two, g, EomMode::solve_alpha_throttle);
  EXPECT_GE(g.equation_evaluations, 4);
  EXPECT_EQ((g.equation_evaluations - 1) % 3, 0) << g.equation_evaluations;
}

TEST(EvaluationCount, ALandingIsFourPerStepAndItsTrims) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  SolveOptions o;
  o.record_history = true;
  const LandingResult l =
      solve_landing(*aircraft, reference::sample_conditions(), reference::sample_landing_rules(), o);
  ASSERT_EQ(l.status, LandingStatus::ok);
  const int steps = integration_steps(l.history);
  const int conditions = static_cast<int>(l.history.size()) - steps;
  EXPECT_GT(l.equation_evaluations, 4 * steps);
  // Each reported condition is at most one trim of 34 evaluations.
  EXPECT_LE(l.equation_evaluations, 4 * steps + 34 * conditions);
}

TEST(EvaluationCount, RecordingTheHistoryCostsNoEvaluations) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const Conditions c = reference::sample_conditions();
  SolveOptions history;
  history.record_history = true;
  const TakeoffResult t = solve_takeoff(*aircraft, c, reference::sample_takeoff_rules());
  const LandingResult l = solve_landing(*aircraft, c, reference::sample_landing_rules());
  EXPECT_GT(t.equation_evaluations, 0);
  EXPECT_EQ(solve_takeoff(*aircraft, c, reference::sample_takeoff_rules(), history).equation_evaluations,
            t.equation_evaluations);
  EXPECT_EQ(solve_landing(*aircraft, c, reference::sample_landing_rules(), history).equation_evaluations,
            l.equation_evaluations);
}

// The balancing passes that come back with the same liftoff speed replay the
// rotation segment's rows without integrating it again.
TEST(EvaluationCount, AReplayedRotationSegmentCostsNone) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  SolveOptions o;
  o.record_history = true;
  const TakeoffResult t =
      solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules(), o);
  ASSERT_EQ(t.status, TakeoffStatus::balanced);
  ASSERT_GT(t.balance_iterations, 0);
  EXPECT_LT(t.equation_evaluations, 4 * integration_steps(t.history));
}

}  // namespace
