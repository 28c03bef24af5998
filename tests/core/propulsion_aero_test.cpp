// THST1 and AERO1/AERO2 branches against hand calculations from the tables.
#include <gtest/gtest.h>

#include <cmath>

#include "aerodynamics.hpp"
#include "flight_state.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "propulsion.hpp"
#include "test_aircraft.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

struct Fixture : ::testing::Test {
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Model model{*aircraft, aircraft->definition().takeoff_limits, 25.0, {}};
  FlightState at(double speed_kt) {
    FlightState s;
    set_altitude(model, s, 0.0);
    s.weight_lb = 135000;
    s.engines_operating = 4;
    s.engine_mode = 0;
    s.throttle = 1.0;
    s.airspeed_fps = speed_kt * constants::fps_per_knot;
    s.qs_lb = half_rho_s(model, s) * s.airspeed_fps * s.airspeed_fps;
    return s;
  }
};

using Propulsion = Fixture;

TEST_F(Propulsion, MaxThrustAtATableSpeed) {
  FlightState s = at(100.0);
  evaluate_thrust(model, s);
  EXPECT_DOUBLE_EQ(s.gross_thrust_lb, 4 * 17400.0);
  EXPECT_DOUBLE_EQ(s.ram_drag_lb, 4 * 3466.0);
}

TEST_F(Propulsion, IdleIsThrottleZero) {
  FlightState s = at(100.0);
  s.throttle = 0.0;
  evaluate_thrust(model, s);
  EXPECT_NEAR(s.gross_thrust_lb, 4 * -30.0, 1e-9);
  EXPECT_NEAR(s.ram_drag_lb, 4 * 3466.0 * (-30.0 / 17400.0), 1e-9);
  s.throttle = 0.5;
  evaluate_thrust(model, s);
  EXPECT_NEAR(s.gross_thrust_lb, 4 * (-30.0 + 0.5 * 17430.0), 1e-9);
}

TEST_F(Propulsion, EngineOutAddsWindmillDragAndLosesAnEngine) {
  AircraftDefinition d = reference::sample_aircraft();
  d.propulsion.windmill_drag_lb.assign(11, 500.0);
  const auto with_windmill = Aircraft::build(d);
  const Model m(*with_windmill, d.takeoff_limits, 25.0, {});
  FlightState s = at(100.0);
  s.engines_operating = 3;
  s.engine_mode = 2;
  evaluate_thrust(m, s);
  EXPECT_DOUBLE_EQ(s.gross_thrust_lb, 3 * 17400.0);
  EXPECT_DOUBLE_EQ(s.ram_drag_lb, 3 * 3466.0 + 500.0);
}

TEST_F(Propulsion, ThreeReverseThrustModes) {
  FlightState s = at(100.0);
  s.reverse_on = true;
  s.engine_mode = 1;  // all engines: ENGNO-2 reverse, two at idle
  evaluate_thrust(model, s);
  EXPECT_NEAR(s.gross_thrust_lb, -6970.0 * 2 + -30.0 * 2, 1e-9);
  s.engine_mode = 2;  // engine out, symmetric: two reverse, one idles
  s.engines_operating = 3;
  evaluate_thrust(model, s);
  EXPECT_NEAR(s.gross_thrust_lb, -6970.0 * 2 + -30.0, 1e-9);
  s.engine_mode = 0;  // none: every engine at idle, ram drag scaled to idle
  s.engines_operating = 4;
  evaluate_thrust(model, s);
  EXPECT_NEAR(s.gross_thrust_lb, -30.0 * 4, 1e-9);
  EXPECT_NEAR(s.ram_drag_lb, std::abs(3466.0 * -30.0 / 17400.0) * 4, 1e-9);
}

TEST_F(Propulsion, ScaleMultipliesEverything) {
  AircraftDefinition d = reference::sample_aircraft();
  d.propulsion.scale = 1.5;
  const auto scaled = Aircraft::build(d);
  const Model m(*scaled, d.takeoff_limits, 25.0, {});
  FlightState s = at(100.0);
  evaluate_thrust(m, s);
  EXPECT_DOUBLE_EQ(s.gross_thrust_lb, 1.5 * 4 * 17400.0);
}

using Aerodynamics = Fixture;

TEST_F(Aerodynamics, ExternallyBlownFlapRemovesTheDirectThrust) {
  FlightState s = at(100.0);
  s.alpha_rad = 8.0 * constants::radians_per_degree;
  evaluate_thrust(model, s);
  evaluate_lift_drag(model, s);
  const double ct = s.gross_thrust_lb / s.qs_lb;
  const LiftDrag table = aircraft->aero_table().lookup(8.0, ct, 25.0);
  EXPECT_NEAR(s.cl, table.cl - ct * std::sin(s.thrust_alpha_rad), 1e-12);
  EXPECT_NEAR(s.cd, table.cd + ct * std::cos(s.thrust_alpha_rad), 1e-12);
  EXPECT_NEAR(s.lift_lb, s.cl * s.qs_lb, 1e-9);
}

TEST_F(Aerodynamics, DumpersAndEngineOutIncrements) {
  FlightState s = at(0.0);  // at rest CT = 0
  s.dumpers_on = true;
  evaluate_thrust(model, s);
  evaluate_lift_drag(model, s);
  EXPECT_NEAR(s.cl, 1.04977 - 2.0, 5e-6);  // the report's -0.95023
  EXPECT_NEAR(s.cd, 0.43691, 5e-6);
  s.dumpers_on = false;
  s.engine_mode = 2;
  evaluate_lift_drag(model, s);
  EXPECT_NEAR(s.cl, 1.04977 - 0.45, 5e-6);
}

TEST_F(Aerodynamics, FirstClmaxCallIsPowerOff) {
  FlightState s = at(0.0);
  evaluate_clmax(model, s);
  EXPECT_TRUE(s.clmax_first_call_done);
  const double clmax = aircraft->aero_table().lookup(27.0, 0.0, 25.0).cl;
  EXPECT_DOUBLE_EQ(s.clmax, clmax);
  EXPECT_NEAR(s.stall_speed_fps, std::sqrt(135000.0 / (clmax * half_rho_s(model, s))), 1e-9);
}

TEST(InternallyBlownFlap, AtRestOnlyTheSlotThrustActs) {
  const auto aircraft = Aircraft::build(fixtures::internally_blown_aircraft());
  const Model m(*aircraft, aircraft->definition().takeoff_limits, 20.0, {});
  FlightState s;
  set_altitude(m, s, 0.0);
  s.weight_lb = 100000;
  s.engines_operating = 4;
  s.engine_mode = 0;
  s.throttle = 1.0;
  s.alpha_rad = 0.0;
  evaluate_thrust(m, s);
  EXPECT_DOUBLE_EQ(s.slot_thrust_lb, 4 * 2500.0);
  evaluate_lift_drag(m, s);
  EXPECT_NEAR(s.lift_lb, 10000.0 * std::sin(20.0 * constants::radians_per_degree), 1e-9);
  EXPECT_NEAR(s.drag_lb, 10000.0 * std::cos(20.0 * constants::radians_per_degree), 1e-9);
}

}  // namespace
