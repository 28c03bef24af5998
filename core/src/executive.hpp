#pragma once
// What PROGRAM MILSTOL does before it calls TAKEOFF or LANDING for one weight
// and runway altitude: the atmosphere at the runway, the headwind converted
// from knots equivalent to true ft/s, and the state a freshly read deck has.
#include "flight_state.hpp"
#include "milstol/conditions.hpp"

namespace milstol::detail {

FlightState start_run(const Model& m, const Conditions& conditions);

}  // namespace milstol::detail
