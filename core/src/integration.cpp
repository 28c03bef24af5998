#include "integration.hpp"

#include <cmath>

#include "equations_of_motion.hpp"
#include "gill.hpp"

namespace milstol::detail {

void evaluate_at_state(const Model& m, FlightState& s, EomMode mode) {
  if (s.xe_dot == 0.0) {
    s.gamma_rad = 0.0;
  } else {
    // On the ground the ratio is +-0, whose arc tangent is itself.
    const double slope = s.ze_dot / s.xe_dot;
    s.gamma_rad = slope == 0.0 ? slope : std::atan(slope);
  }
  const double v_squared = s.xe_dot * s.xe_dot + s.ze_dot * s.ze_dot;
  s.airspeed_fps = std::sqrt(v_squared);
  s.alpha_rad = s.theta_rad - s.gamma_rad + m.wing_incidence_rad;
  set_altitude(m, s, s.altitude_ft);
  s.qs_lb = half_rho_s(m, s) * v_squared;
  equations_of_motion(m, s, mode);
}

void integration_step(const Model& m, FlightState& s, EomMode mode) {
  for (;;) {
    const int pass = s.gill_pass;
    evaluate_at_state(m, s, mode);
    const double xe_accel = s.ax_fps2, ze_accel = s.az_fps2;
    if (pass == 1 || pass == 2 || pass == 4) s.time_s += 0.5 * s.step_s;
    const double ground_speed = s.xe_dot - s.headwind_fps;
    gill_pass(ground_speed, s.xe_ft, s.gill.distance, pass, s.step_s);
    gill_pass(xe_accel, s.xe_dot, s.gill.airspeed, pass, s.step_s);
    if (s.integrate == Integrate::with_height) {
      gill_pass(s.ze_dot, s.ze_ft, s.gill.height, pass, s.step_s);
      gill_pass(ze_accel, s.ze_dot, s.gill.climb_rate, pass, s.step_s);
    }
    if (s.integrate != Integrate::speed_distance) gill_pass(s.pitch_rate_rps, s.theta_rad, s.gill.theta, pass, s.step_s);
    if (pass == 5) {
      s.gill_pass = 2;
      return;
    }
    s.gill_pass = (pass == 1) ? 3 : pass + 1;
  }
}

}  // namespace milstol::detail
