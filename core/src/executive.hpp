#pragma once
// What PROGRAM MILSTOL does before it calls TAKEOFF or LANDING for one weight
// and runway altitude: the atmosphere at the runway, the headwind converted
// from knots equivalent to true ft/s (a reported wind is in true knots
// already), and the state a freshly read deck has.
#include "environment.hpp"
#include "flight_state.hpp"

namespace milstol::detail {

FlightState start_run(const Model& m, const RunEnvironment& environment);
// The same for conditions under the 1973 rules (their environment resolved here).
FlightState start_run(const Model& m, const Conditions& conditions);

}  // namespace milstol::detail
