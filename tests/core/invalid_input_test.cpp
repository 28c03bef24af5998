// Bad input is a typed error naming the field; a case that cannot be solved
// returns within its caps with a status that says so.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.field() + ": " + e.rule();
  }
  return "no error";
}

TEST(InvalidAircraft, NamesTheField) {
  AircraftDefinition d = reference::sample_aircraft();
  d.aero_tables.alpha_deg[3] = d.aero_tables.alpha_deg[2];
  EXPECT_EQ(field_of([&] { Aircraft::build(d); }),
            "aero_tables/alpha_deg/3: breakpoints must be strictly increasing");

  d = reference::sample_aircraft();
  d.aero_tables.lift_coefficient.pop_back();
  EXPECT_EQ(field_of([&] { Aircraft::build(d); }), "aero_tables/lift_coefficient: must have 160 values, has 159");

  d = reference::sample_aircraft();
  d.propulsion.ram_drag_lb[4] = std::nan("");
  EXPECT_EQ(field_of([&] { Aircraft::build(d); }), "propulsion/ram_drag_lb/4: must be a finite number");

  d = reference::sample_aircraft();
  d.wing_area_ft2 = -1;
  EXPECT_EQ(field_of([&] { Aircraft::build(d); }), "wing_area_ft2: must be > 0");

  d = reference::sample_aircraft();
  d.propulsion.engine_count = 2.5;
  EXPECT_EQ(field_of([&] { Aircraft::build(d); }), "propulsion/engine_count: must be a whole number from 2 to 16");

  d = reference::sample_aircraft();
  d.propulsion.reverse_thrust_lb = {1, 2, 3};
  EXPECT_EQ(field_of([&] { Aircraft::build(d); }), "propulsion/reverse_thrust_lb: must have 11 values, has 3");
}

TEST(InvalidConditions, NamesTheField) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions c = reference::sample_conditions();
  c.weight_lb = -135000;
  EXPECT_EQ(field_of([&] { solve_takeoff(*aircraft, c, reference::sample_takeoff_rules()); }),
            "weight_lb: must be > 0 and at most 5000000");
  c = reference::sample_conditions();
  c.headwind_kt = std::nan("");
  EXPECT_EQ(field_of([&] { solve_landing(*aircraft, c, reference::sample_landing_rules()); }),
            "headwind_kt: must be a finite number");
  c = reference::sample_conditions();
  c.runway_altitude_ft = INFINITY;
  EXPECT_EQ(field_of([&] { solve_takeoff(*aircraft, c, reference::sample_takeoff_rules()); }),
            "runway_altitude_ft: must be a finite number");
  TakeoffRules r = reference::sample_takeoff_rules();
  r.vmcg_kt = 0;
  EXPECT_EQ(field_of([&] { solve_takeoff(*aircraft, reference::sample_conditions(), r); }), "vmcg_kt: must be > 0 and at most 400");
  LandingRules l = reference::sample_landing_rules();
  l.glide_slope_deg = 3;
  EXPECT_EQ(field_of([&] { solve_landing(*aircraft, reference::sample_conditions(), l); }),
            "glide_slope_deg: must be >= -45 and < 0");
}

TEST(Unsolvable, TooHeavyToLiftOffWithinTheGroundContactAngle) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions c = reference::sample_conditions();
  c.weight_lb = 400000;
  const auto start = std::chrono::steady_clock::now();
  const TakeoffResult r = solve_takeoff(*aircraft, c, reference::sample_takeoff_rules());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_NE(r.status, TakeoffStatus::balanced);
  EXPECT_NE(r.status, TakeoffStatus::balanced_at_vmcg);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.back().severity, Severity::error);
}

TEST(Unsolvable, NoThrustNeverReachesV1) {
  AircraftDefinition d = reference::sample_aircraft();
  for (double& t : d.propulsion.max_gross_thrust_lb) t = 1.0;  // a glider on the runway
  const auto aircraft = Aircraft::build(d);
  SolveOptions o;
  o.limits.max_steps_per_segment = 2000;
  const TakeoffResult r = solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules(), o);
  EXPECT_NE(r.status, TakeoffStatus::balanced) << to_string(r.status);
  EXPECT_NE(r.status, TakeoffStatus::balanced_at_vmcg);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.back().severity, Severity::error);
}

TEST(Unsolvable, DeadlineEndsTheRunWithAStatus) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  SolveOptions o;
  o.deadline = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  const TakeoffResult r = solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules(), o);
  EXPECT_EQ(r.status, TakeoffStatus::deadline_exceeded);
  const LandingResult l = solve_landing(*aircraft, reference::sample_conditions(), reference::sample_landing_rules(), o);
  EXPECT_EQ(l.status, LandingStatus::deadline_exceeded);
}

}  // namespace

namespace {

TEST(Limits, HistoryIsCutAtItsCapWithAWarning) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  SolveOptions o;
  o.record_history = true;
  o.limits.max_history_rows = 50;
  const TakeoffResult r = solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules(), o);
  EXPECT_EQ(r.history.size(), 50u);
  EXPECT_EQ(r.status, TakeoffStatus::balanced);  // the answer itself is whole
  bool warned = false;
  for (const Warning& w : r.warnings) warned = warned || w.code == "HISTORY_TRUNCATED";
  EXPECT_TRUE(warned);
}

}  // namespace

namespace {

TEST(Unsolvable, AnEngineOutAircraftThatCannotAccelerateEndsWithAStatusAndItsSpeeds) {
  AircraftDefinition d = reference::sample_aircraft();
  d.propulsion.scale = 0.7;  // too little thrust with one engine out
  const auto aircraft = Aircraft::build(d);
  SolveOptions o;
  o.record_history = true;
  const TakeoffResult r = solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules(), o);
  EXPECT_EQ(r.status, TakeoffStatus::integration_limit);
  EXPECT_EQ(r.warnings.back().code, "NON_FINITE_STATE");
  EXPECT_EQ(r.vmcg_kt, 65.0);  // what is known is still reported
  EXPECT_GT(r.vstall_kt, 0.0);
  for (const HistoryRow& row : r.history) ASSERT_TRUE(std::isfinite(row.airspeed_kt) && std::isfinite(row.distance_ft));
}

}  // namespace
