#pragma once
#include "flight_state.hpp"

namespace milstol::detail {

// GINTG: one step of s.step_s (negative integrates backwards) in four Gill
// passes, each taking the accelerations from AEQFM in mode `mode`. On return
// the forces, airspeed and alpha are those of the fourth pass, as the listing
// leaves them; XE, XEDOT (and ZE, ZEDOT, THETR) are the step's end values.
void integration_step(const Model& m, FlightState& s, EomMode mode);

}  // namespace milstol::detail
