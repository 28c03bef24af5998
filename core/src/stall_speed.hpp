#pragma once
// Power-on stall speed with the critical engine failed (TAKEOFF 160-174,
// LANDING 50-65): the speed at which lift at CLMAX plus the thrust's vertical
// component carries the weight, iterated on Mach number with NWRP2's secant.
#include "flight_state.hpp"

namespace milstol::detail {

struct StallSpeed {
  double speed_fps = 0;
  int iterations = 0;
  bool converged = false;
};

struct StallIterationRules {
  bool count_headwind = false;  // TAKEOFF tests (VTF+VWF) > 1, LANDING VTF > 1
  int max_steps = 10;           // TAKEOFF 10, LANDING 15
};

// Leaves one engine out (engines_operating - 1, engine_mode 2) and
// s.stall_speed_fps set, as the listing does; the caller restores the engines.
StallSpeed engine_out_stall_speed(const Model& m, FlightState& s, const StallIterationRules& rules);

// Ours: FAR 25.103's reference stall speed VSR, the 1 g stall with zero
// thrust (CLmax at a thrust coefficient of 0, no engine-out increment), at
// the state's altitude and weight.
double reference_stall_speed_fps(const Model& m, FlightState s);

}  // namespace milstol::detail
