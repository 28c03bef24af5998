// The continued takeoff past liftoff to the screen height, in the same
// two-degree-of-freedom equations: its energy balance, its growth with the
// screen height, and the agreement of the two accuracy modes.
#include <gtest/gtest.h>

#include <cmath>

#include "environment.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "takeoff_segments.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

SolveOptions mode(Accuracy accuracy, double tolerance = 1e-8) {
  SolveOptions o;
  o.accuracy = {accuracy, tolerance};
  return o;
}

// Drives the takeoff pieces directly: all engines from rest to VR, the
// rotation to liftoff, then the climb, either through climb_to or sampled
// at a fine fixed interval to add up the work of the forces along the path.
class ClimbProbe : TakeoffSegments {
 public:
  ClimbProbe(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules, const SolveOptions& o)
      : TakeoffSegments(aircraft, env, rules, o) {}

  // Specific energy per unit weight (ft): V^2 / 2g + h, in the air mass.
  double energy_height_ft() const {
    const double v = std::hypot(s_.xe_dot, s_.ze_dot);
    return v * v / (2.0 * constants::gravity_fps2) + s_.ze_ft;
  }
  // (T cos(alpha_TH) - D - D_R) V / W: the power of the forces along the
  // path per unit weight, at the state's forces.
  double specific_power_fps() const {
    const double along = s_.gross_thrust_lb * std::cos(s_.thrust_alpha_rad) - s_.drag_lb - s_.ram_drag_lb;
    return along * s_.airspeed_fps / s_.weight_lb;
  }

  bool to_liftoff(double vr_fps) {
    start_from_rest(Engines::all);
    return accelerate_to(vr_fps, segment::ground_run) && rotate_to_liftoff();
  }
  double attitude_rad() { return climb_attitude_rad(); }
  const FlightState& state() const { return s_; }
  void start_at(const FlightState& state) { s_ = state; }
  bool climb(double height_ft, double attitude, ScreenPoint& at) {
    std::vector<ScreenPoint> crossings;
    if (!climb_to({height_ft}, attitude, crossings)) return false;
    at = crossings.front();
    return true;
  }

  // The same pitch law, integrated in intervals of dt_s up to `until_s`,
  // the work added up by Simpson's rule over the samples.
  double work_ft(double attitude, double until_s, double dt_s) {
    s_.integrate = Integrate::with_height;
    s_.ze_ft = s_.ze_dot = 0.0;
    s_.step_s = dt_s;
    s_.gill_pass = 1;
    const double rate = rules_.rotation_rate_dps * constants::radians_per_degree;
    const double hold_at_s = s_.time_s + (attitude - s_.theta_rad) / rate;
    s_.pitch_rate_rps = rate;
    const double start_s = s_.time_s;
    const int n = 2 * static_cast<int>(std::round((until_s - start_s) / (2 * dt_s)));
    const double h = (until_s - start_s) / n;
    std::vector<double> power;
    integrate_until({}, start_s, segment::climb);  // the forces at the start
    power.push_back(specific_power_fps());
    for (int i = 1; i <= n; ++i) {
      const double t = start_s + i * h;
      if (s_.pitch_rate_rps != 0.0 && t > hold_at_s) {
        integrate_until({}, hold_at_s, segment::climb);
        s_.pitch_rate_rps = 0.0;
      }
      integrate_until({}, t, segment::climb);
      power.push_back(specific_power_fps());
    }
    double sum = power.front() + power.back();
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * power[static_cast<size_t>(i)];
    return sum * h / 3.0;
  }
};

class Climb : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions sample = reference::sample_conditions();
  TakeoffRules rules = reference::sample_takeoff_rules();
  RunEnvironment env = resolve_environment(*aircraft, sample, RuleSet::milstol_1973, std::nullopt, 0.3);
  double vr_fps = 89.66 * constants::fps_per_knot;
};

// Work of the forces along the path (thrust minus drag and ram drag) from
// liftoff to the screen equals the change of kinetic plus potential energy.
// The climb is integrated by climb_to in each mode; the work, independently,
// at 0.01 s intervals in converged mode at 1e-11 (Simpson).
TEST_F(Climb, TheIntegratedClimbSatisfiesTheEnergyBalance) {
  for (const Accuracy accuracy : {Accuracy::faithful, Accuracy::converged}) {
    const SolveOptions options = mode(accuracy);  // the run keeps a reference to it
    ClimbProbe climb(*aircraft, env, rules, options);
    ASSERT_TRUE(climb.to_liftoff(vr_fps));
    const double attitude = climb.attitude_rad();
    const double liftoff_energy_ft = climb.energy_height_ft();
    const FlightState liftoff = climb.state();
    ScreenPoint screen;
    ASSERT_TRUE(climb.climb(50.0, attitude, screen));
    const double v = screen.airspeed_kt * constants::fps_per_knot;
    const double change_ft = v * v / (2.0 * constants::gravity_fps2) + screen.height_ft - liftoff_energy_ft;

    // From the same liftoff state as climb_to's, to the same time.
    const SolveOptions fine_options = mode(Accuracy::converged, 1e-11);
    ClimbProbe fine(*aircraft, env, rules, fine_options);
    fine.start_at(liftoff);
    const double start_energy_ft = fine.energy_height_ft();
    const double work_ft = fine.work_ft(attitude, screen.time_s, 0.01);
    // The fine run's own end state balances its work to 10^-6 of the change.
    EXPECT_NEAR(work_ft, fine.energy_height_ft() - start_energy_ft, 1e-6 * change_ft);
    // climb_to's: 2 x 10^-4 faithful (0.2 s steps, the screen found by
    // linear interpolation; measured 4.7 x 10^-5), 2 x 10^-6 converged
    // (measured 1.7 x 10^-7); the change is 68 ft of energy height.
    EXPECT_GT(change_ft, 50.0);
    EXPECT_NEAR(work_ft, change_ft, (accuracy == Accuracy::faithful ? 2e-4 : 2e-6) * change_ft)
        << (accuracy == Accuracy::faithful ? "faithful" : "converged");
  }
}

TEST_F(Climb, TheDistanceGrowsWithTheScreenHeight) {
  Conditions light = sample;
  light.weight_lb = 110000;  // climbs with an engine out (R/C at liftoff +335 ft/min)
  for (const Accuracy accuracy : {Accuracy::faithful, Accuracy::converged}) {
    double previous_eo = 0, previous_ae = 0;
    for (double screen_ft : {15.0, 35.0, 50.0, 100.0}) {
      TakeoffRules r = rules;
      r.screen_height_ft = screen_ft;
      const TakeoffResult t = solve_takeoff(*aircraft, light, r, mode(accuracy));
      ASSERT_TRUE(t.engine_out_path && t.all_engines_path);
      ASSERT_TRUE(t.engine_out_path->reached_screen) << screen_ft;
      ASSERT_TRUE(t.all_engines_path->reached_screen) << screen_ft;
      EXPECT_EQ(t.engine_out_path->screen.height_ft, screen_ft);
      EXPECT_GT(t.engine_out_path->screen.distance_ft, previous_eo) << screen_ft;
      EXPECT_GT(t.all_engines_path->screen.distance_ft, previous_ae) << screen_ft;
      EXPECT_GT(t.engine_out_path->screen.distance_ft, t.continued_distance_ft);
      EXPECT_EQ(t.engine_out_path->liftoff_distance_ft, t.continued_distance_ft);
      previous_eo = t.engine_out_path->screen.distance_ft;
      previous_ae = t.all_engines_path->screen.distance_ft;
    }
  }
}

// The fixed-step and converged climbs differ by what the ground run from
// rest already differs by (1.3 ft and 0.08 s in the 1973 ground run to V1
// of the sample: the at-rest switch of the thrust coefficient within the
// first 1 s step), and little more.
TEST_F(Climb, ConvergedAgreesWithFixedStepsWithinTheDiscretisationDifference) {
  TakeoffRules r = rules;
  r.screen_height_ft = 35.0;
  Conditions light = sample;
  light.weight_lb = 110000;
  for (const Conditions& c : {sample, light}) {
    const TakeoffResult fixed = solve_takeoff(*aircraft, c, r);
    const TakeoffResult exact = solve_takeoff(*aircraft, c, r, mode(Accuracy::converged));
    const TakeoffPath& a = *fixed.all_engines_path;
    const TakeoffPath& b = *exact.all_engines_path;
    ASSERT_TRUE(a.reached_screen && b.reached_screen);
    EXPECT_NEAR(a.liftoff_distance_ft, b.liftoff_distance_ft, 3.0);
    EXPECT_NEAR(a.screen.distance_ft, b.screen.distance_ft, 3.0);
    EXPECT_NEAR(a.screen.distance_ft - a.liftoff_distance_ft, b.screen.distance_ft - b.liftoff_distance_ft, 1.0);
    EXPECT_NEAR(a.screen.airspeed_kt, b.screen.airspeed_kt, 0.05);
    EXPECT_NEAR(a.screen.time_s, b.screen.time_s, 0.15);
    EXPECT_NEAR(a.screen.climb_gradient_percent, b.screen.climb_gradient_percent, 0.05);
  }
  const TakeoffResult fixed = solve_takeoff(*aircraft, light, r);
  const TakeoffResult exact = solve_takeoff(*aircraft, light, r, mode(Accuracy::converged));
  ASSERT_TRUE(fixed.engine_out_path->reached_screen && exact.engine_out_path->reached_screen);
  EXPECT_NEAR(fixed.engine_out_path->screen.distance_ft - fixed.engine_out_path->liftoff_distance_ft,
              exact.engine_out_path->screen.distance_ft - exact.engine_out_path->liftoff_distance_ft, 1.0);
}

TEST_F(Climb, AnEngineOutAircraftThatCannotClimbIsSaidNotToReachTheScreen) {
  // The sample at 135,000 lb: R/C available at liftoff -440 ft/min.
  TakeoffRules r = rules;
  r.screen_height_ft = 35.0;
  const TakeoffResult t = solve_takeoff(*aircraft, sample, r);
  EXPECT_EQ(t.status, TakeoffStatus::balanced);
  EXPECT_LT(t.climb_rate_at_liftoff_fpm, 0.0);
  EXPECT_FALSE(t.engine_out_path->reached_screen);
  EXPECT_TRUE(t.all_engines_path->reached_screen);
  bool warned = false;
  for (const Warning& w : t.warnings) warned = warned || w.code == "SCREEN_NOT_REACHED";
  EXPECT_TRUE(warned);
}

TEST_F(Climb, WithoutAScreenHeightThe1973TakeoffEndsAtLiftoff) {
  const TakeoffResult t = solve_takeoff(*aircraft, sample, rules);
  EXPECT_FALSE(t.engine_out_path);
  EXPECT_FALSE(t.all_engines_path);
}

}  // namespace
