#pragma once
// The converged-accuracy integrator: the same equations as GINTG's (AEQFM in
// mode 1 on the variables the segment's INT selects), advanced by the
// Dormand-Prince 5(4) pair with error control, and events located by root
// finding on the integrated state instead of the listing's linear
// interpolation between steps.
#include "flight_state.hpp"

namespace milstol::detail {

// Where a segment ends. Each event's function is positive before it and
// crosses zero at it.
struct Event {
  enum class Kind {
    none,                    // only the time limit ends the advance
    airspeed_falls_to,       // backwards to V1, or VR
    airspeed_rises_to,       // the ground run to V1
    attitude_falls_to_zero,  // alpha down to the wing incidence (theta = 0 on the ground)
    ground_speed_falls_to_zero,  // a stop
    normal_load_vanishes,    // liftoff: lift and thrust carry the weight's normal component
    height_rises_to,         // the screen height (ze, above the runway)
    height_falls_to_zero,    // touchdown
    sink_rate_falls_to,      // -ze_dot down to `value`
    flare_ends,              // the sink rate down to `value`, or touchdown, whichever first
  };
  Kind kind = Kind::none;
  double speed_fps = 0;
  double value = 0;  // ft (heights), ft/s (sink rate)
};

// The event's function at the state s holds (positive before the event);
// the liftoff's needs the forces, which it evaluates there.
double event_value_at(const Model& m, FlightState& s, const Event& e);

enum class Advance { event, time_limit, step_limit, non_finite };

// Called after every accepted step with the state at its end (forces
// evaluated there); false stops the advance (step cap or deadline).
class StepObserver {
 public:
  virtual bool accepted_step() = 0;

 protected:
  ~StepObserver() = default;
};

// Advances s from s.time_s in the direction of s.step_s (whose magnitude is
// the first step tried, and on return the step to try next) until the event
// or until the time reaches `time_limit_s` (which it lands on exactly). On
// return s holds the end state with the forces evaluated at it.
Advance advance_adaptive(const Model& m, FlightState& s, const Event& event, double time_limit_s,
                         StepObserver& observer);

}  // namespace milstol::detail
