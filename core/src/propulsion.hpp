#pragma once
#include "flight_state.hpp"

namespace milstol::detail {

// THST1: gross thrust TGROS, ram drag DWA and slot thrust THMOM for the
// current airspeed, throttle, engines operating and reverse mode.
void evaluate_thrust(const Model& m, FlightState& s);

}  // namespace milstol::detail
