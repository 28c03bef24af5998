#pragma once
#include "flight_state.hpp"

namespace milstol::detail {

// AEQFM: equations (1) and (2) of the report, with ground friction in mode 1,
// trimmed for the unknowns of `mode` (alpha; alpha and throttle) so that the
// normal and tangential load factors equal GN and GT. A trim that does not
// converge within the listing's 33 evaluations leaves the last point and
// counts a failure in s.trim_failures (the listing's IERR = 3).
void equations_of_motion(const Model& m, FlightState& s, EomMode mode);

}  // namespace milstol::detail
