#pragma once
// The energy the wheel brakes absorb in a stop (docs/method.md, "TOLD:
// brake energy").
#include "flight_state.hpp"

namespace milstol::detail {

struct BrakeWork {
  double energy_ft_lb = 0;  // all brakes together
  bool stops = true;        // false: somewhere the braked aircraft does not decelerate
  int evaluations = 0;      // of the equations of motion
};

// From `braked`, the state as the brakes came on (brakes, dumpers, reverse
// and throttle as they stay to rest, on the ground at zero attitude), to
// rest: the work of the brakes' share of the friction, (mu - mu_roll) N,
// over the ground distance, integral of F_b u du / |a| in the ground speed
// u (composite Simpson, panels of at most 0.5 kt). That is the kinetic
// energy relative to the runway at brake application less the work of the
// drag, the thrust (idle or reverse), the rolling friction and the slope.
BrakeWork brake_work(const Model& m, FlightState braked, double rolling_friction);

}  // namespace milstol::detail
