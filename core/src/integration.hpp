#pragma once
#include "flight_state.hpp"

namespace milstol::detail {

// GINTG's set-up of each pass: gamma, airspeed and alpha from the integrated
// variables (XEDOT, ZEDOT, THETR), the air at the current altitude, then
// AEQFM in `mode` for the accelerations.
void evaluate_at_state(const Model& m, FlightState& s, EomMode mode);

// GINTG: one step of s.step_s (negative integrates backwards) in four Gill
// passes, each taking the accelerations from AEQFM in mode `mode`. On return
// the forces, airspeed and alpha are those of the fourth pass, as the listing
// leaves them; XE, XEDOT (and ZE, ZEDOT, THETR) are the step's end values.
void integration_step(const Model& m, FlightState& s, EomMode mode);

}  // namespace milstol::detail
