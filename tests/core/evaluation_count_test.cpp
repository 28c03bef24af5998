// The count of equation-of-motion evaluations a run reports: what the
// benchmarks divide their time by (docs/performance.md, "Solver floor").
#include <gtest/gtest.h>

#include "equations_of_motion.hpp"
#include "executive.hpp"
#include "flight_state.hpp"
#include "integration.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "test_aircraft.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

class EvaluationCount : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { sample_ = Aircraft::build(reference::sample_aircraft()); }

  // The state a sample run starts from, rolling at `speed_fps` on full thrust.
  static FlightState rolling(const Model& m, double speed_fps) {
    FlightState s = start_run(m, reference::sample_conditions());
    s.throttle = 1.0;
    s.friction = 0.1;
    s.airspeed_fps = s.xe_dot = speed_fps;
    s.qs_lb = half_rho_s(m, s) * speed_fps * speed_fps;
    return s;
  }
  static SolveOptions recording(bool history) {
    SolveOptions o;
    o.record_history = history;
    return o;
  }
  static TakeoffResult sample_takeoff(bool history) {
    return solve_takeoff(*sample_, reference::sample_conditions(), reference::sample_takeoff_rules(),
                         recording(history));
  }
  static LandingResult sample_landing(bool history) {
    return solve_landing(*sample_, reference::sample_conditions(), reference::sample_landing_rules(),
                         recording(history));
  }
  static int integration_steps(const std::vector<HistoryRow>& history) {
    int steps = 0;
    for (const HistoryRow& r : history) steps += r.integration_step ? 1 : 0;
    return steps;
  }

  static inline std::shared_ptr<const Aircraft> sample_;
};

TEST_F(EvaluationCount, OneForAnEvaluationFourForAGillStep) {
  const Model m(*sample_, sample_->definition().takeoff_limits, 25.0, {DayType::hot});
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
TEST_F(EvaluationCount, ATrimCountsEveryPointItEvaluates) {
  const auto linear = Aircraft::build(fixtures::linear_lift_aircraft());
  const Model one(*linear, linear->definition().takeoff_limits, 20.0, {});
  FlightState s = rolling(one, 160.0);
  s.weight_lb = 100000;
  s.gn = 1.0;
  equations_of_motion(one, s, EomMode::solve_alpha_tangential);
  EXPECT_GE(s.equation_evaluations, 3);  // the start is not trimmed: at least one Newton step
  EXPECT_EQ((s.equation_evaluations - 1) % 2, 0) << s.equation_evaluations;

  const Model two(*sample_, sample_->definition().landing_limits, 50.0, {DayType::hot});
  FlightState g = rolling(two, 78.047 * constants::fps_per_knot);
  g.friction = 0.0;
  g.gamma_rad = -5.226 * constants::radians_per_degree;
  g.gn = 1.0;
  g.gt = 0.0;
  equations_of_motion(two, g, EomMode::solve_alpha_throttle);
  EXPECT_GE(g.equation_evaluations, 4);
  EXPECT_EQ((g.equation_evaluations - 1) % 3, 0) << g.equation_evaluations;
}

TEST_F(EvaluationCount, ALandingIsFourPerStepAndItsTrims) {
  const LandingResult l = sample_landing(true);
  ASSERT_EQ(l.status, LandingStatus::ok);
  const int steps = integration_steps(l.history);
  const int conditions = static_cast<int>(l.history.size()) - steps;
  EXPECT_GT(l.equation_evaluations, 4 * steps);
  // Each reported condition is at most one trim of 34 evaluations.
  EXPECT_LE(l.equation_evaluations, 4 * steps + 34 * conditions);
}

TEST_F(EvaluationCount, RecordingTheHistoryCostsNoEvaluations) {
  const int takeoff = sample_takeoff(false).equation_evaluations;
  EXPECT_GT(takeoff, 0);
  EXPECT_EQ(sample_takeoff(true).equation_evaluations, takeoff);
  EXPECT_EQ(sample_landing(true).equation_evaluations, sample_landing(false).equation_evaluations);
}

// The balancing passes that come back with the same liftoff speed replay the
// rotation segment's rows without integrating it again.
TEST_F(EvaluationCount, AReplayedRotationSegmentCostsNone) {
  const TakeoffResult t = sample_takeoff(true);
  ASSERT_EQ(t.status, TakeoffStatus::balanced);
  ASSERT_GT(t.balance_iterations, 0);
  EXPECT_LT(t.equation_evaluations, 4 * integration_steps(t.history));
}

}  // namespace
