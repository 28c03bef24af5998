// TRIM + AEQFM converging on points known independently.
#include <gtest/gtest.h>

#include <cmath>

#include "equations_of_motion.hpp"
#include "flight_state.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "test_aircraft.hpp"
#include "trim.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

FlightState state_at(const Model& m, double weight_lb, double speed_fps) {
  FlightState s;
  set_altitude(m, s, 0.0);
  s.weight_lb = weight_lb;
  s.engines_operating = 4;
  s.engine_mode = 0;
  s.throttle = 1.0;
  s.airspeed_fps = speed_fps;
  s.qs_lb = half_rho_s(m, s) * speed_fps * speed_fps;
  return s;
}

TEST(Trim, LiftBalanceOfALinearLiftAircraft) {
  const auto aircraft = Aircraft::build(fixtures::linear_lift_aircraft());
  const Model m(*aircraft, aircraft->definition().takeoff_limits, 20.0, {});
  FlightState s = state_at(m, 100000.0, 160.0);
  s.alpha_rad = 0.0;
  s.gamma_rad = 0.0;
  s.gn = 1.0;
  equations_of_motion(m, s, EomMode::solve_alpha_tangential);
  // Independent answer: (0.2 + 0.1 a_deg) qS + T sin(a) = W, by bisection.
  const double qs = s.qs_lb, thrust = s.gross_thrust_lb;
  auto excess = [&](double a_deg) {
    return (0.2 + 0.1 * a_deg) * qs + thrust * std::sin(a_deg * constants::radians_per_degree) - 100000.0;
  };
  double lo = -4, hi = 32;
  for (int i = 0; i < 200; ++i) ((excess(0.5 * (lo + hi)) > 0) ? hi : lo) = 0.5 * (lo + hi);
  const double exact_deg = 0.5 * (lo + hi);
  const double slope_lb_per_deg = 0.1 * qs + thrust * std::cos(exact_deg * constants::radians_per_degree) *
                                                 constants::radians_per_degree;
  const double tolerance_deg = 0.0002 * 100000.0 / slope_lb_per_deg;  // the listing's 0.0002 g
  EXPECT_NEAR(s.alpha_rad * constants::degrees_per_radian, exact_deg, tolerance_deg);
  EXPECT_LE(std::abs(s.an_fps2 / constants::gravity_fps2), 0.0002);
  EXPECT_EQ(s.trim_failures, 0);
}

TEST(Trim, GlideWithAlphaAndThrottleOnTheSampleAircraft) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const Model m(*aircraft, aircraft->definition().landing_limits, 50.0, {DayType::hot});
  FlightState s = state_at(m, 135000.0, 78.047 * constants::fps_per_knot);
  s.gamma_rad = -5.226 * constants::radians_per_degree;
  s.gn = 1.0;
  s.gt = 0.0;
  equations_of_motion(m, s, EomMode::solve_alpha_throttle);
  EXPECT_LE(std::abs(s.an_fps2 / constants::gravity_fps2), 0.0002);
  EXPECT_LE(std::abs(s.at_fps2 / constants::gravity_fps2), 0.0002);
  EXPECT_GT(s.throttle, 0.0);
  EXPECT_LT(s.throttle, 1.0);
  EXPECT_EQ(s.trim_failures, 0);
}

TEST(Trim, SingularDerivativesAreReported) {
  Trim trim;
  const double a[2] = {0.5, 0.5};
  double v[2] = {0.0, 0.0};
  const double pv[2] = {0.1, 0.1};
  const double tol[2] = {1e-4, 1e-4};
  ASSERT_EQ(trim.step(2, a, v, pv, tol), Trim::Step::evaluate_again);  // perturb v0
  ASSERT_EQ(trim.step(2, a, v, pv, tol), Trim::Step::evaluate_again);  // perturb v1
  EXPECT_EQ(trim.step(2, a, v, pv, tol), Trim::Step::singular);        // a did not move
}

TEST(Trim, NewtonStepOnALinearSystem) {
  // a = J v - b with J = [[2, 1], [1, 3]], b = [1, 2]: one Newton step lands.
  Trim trim;
  double v[2] = {0.0, 0.0};
  const double pv[2] = {0.01, -0.02};
  const double tol[2] = {1e-9, 1e-9};
  auto residual = [&](double* a) {
    a[0] = 2 * v[0] + v[1] - 1;
    a[1] = v[0] + 3 * v[1] - 2;
  };
  double a[2];
  for (int i = 0; i < 3; ++i) {
    residual(a);
    ASSERT_EQ(trim.step(2, a, v, pv, tol), Trim::Step::evaluate_again);
  }
  residual(a);
  EXPECT_EQ(trim.step(2, a, v, pv, tol), Trim::Step::converged);
  EXPECT_NEAR(v[0], 0.2, 1e-12);
  EXPECT_NEAR(v[1], 0.6, 1e-12);
}

}  // namespace
