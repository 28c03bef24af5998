#pragma once
#include "flight_state.hpp"

namespace milstol::detail {

// AERO1: CLMAX at the stall alpha for the current thrust coefficient. Its first
// call (and any call at V <= 1 ft/s) looks up CT = 0 and sets the power-off
// stall speed VSF, as the listing's static flag II does.
void evaluate_clmax(const Model& m, FlightState& s);

// AERO2: CL, CD, lift and drag at the current alpha, thrust coefficient and
// flap, with lift dumper or engine-out increments and flat-plate drag. Sets
// the thrust axis angle ALTHR and its sine and cosine (thrust_alpha_trig).
void evaluate_lift_drag(const Model& m, FlightState& s);

}  // namespace milstol::detail
