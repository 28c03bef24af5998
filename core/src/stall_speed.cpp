#include "stall_speed.hpp"

#include <algorithm>
#include <cmath>

#include "aerodynamics.hpp"
#include "propulsion.hpp"

namespace milstol::detail {
namespace {

// NWRP2: the first call steps x by dx, later calls take the secant root.
struct Secant {
  double y_saved = 0, x_saved = 0;
  void step(double& dx, double y, double& x) {
    if (dx != 0.0) {
      y_saved = y;
      x_saved = x;
      x += dx;
      dx = 0.0;
      return;
    }
    const double previous = x;
    x = x - y * (x - x_saved) / (y - y_saved);
    x_saved = previous;
    y_saved = y;
  }
};

}  // namespace

StallSpeed engine_out_stall_speed(const Model& m, FlightState& s, const StallIterationRules& rules) {
  evaluate_clmax(m, s);  // first call: power-off VSF, the starting guess
  const double stall_thrust_angle = m.stall_alpha_rad - m.wing_incidence_rad + m.thrust_incidence_rad;  // ALTMR
  const double rhos = half_rho_s(m, s);
  const double sound = s.air.speed_of_sound_fps;
  double guess = s.stall_speed_fps;  // VTF1
  s.engines_operating -= 1.0;
  s.engine_mode = 2;
  s.throttle = 1.0;
  double mach = guess / sound;
  s.airspeed_fps = guess;
  double dmach = 0.0;
  Secant secant;
  StallSpeed out;
  for (int step = 0;; ++step) {
    evaluate_thrust(m, s);
    evaluate_clmax(m, s);
    const double test_speed = s.airspeed_fps + (rules.count_headwind ? s.headwind_fps : 0.0);
    if (m.configuration == Configuration::externally_blown_flap && test_speed > 1.0)
      s.clmax -= s.gross_thrust_lb * std::sin(stall_thrust_angle) / (s.airspeed_fps * s.airspeed_fps * rhos);
    s.airspeed_fps = std::sqrt((s.weight_lb - s.gross_thrust_lb * std::sin(stall_thrust_angle)) / (rhos * s.clmax));
    const double error = (guess - s.airspeed_fps) / s.airspeed_fps;  // YVTF
    out.iterations = step;
    if (std::abs(error) <= m.numerics.stall_speed_tolerance) {
      out.converged = true;
      break;
    }
    if (!std::isfinite(error)) break;
    if (step == 0) dmach = mach - s.airspeed_fps / sound;
    secant.step(dmach, error, mach);
    if (step + 1 > std::max(rules.max_steps, m.numerics.min_stall_steps)) {
      s.airspeed_fps = mach * sound;
      out.iterations = step + 1;
      break;
    }
    guess = mach * sound;
    s.airspeed_fps = guess;
  }
  s.stall_speed_fps = s.airspeed_fps;
  out.speed_fps = s.airspeed_fps;
  return out;
}

double reference_stall_speed_fps(const Model& m, FlightState s) {
  s.airspeed_fps = 0.0;  // AERO1's first call: power off
  s.engine_mode = 0;
  s.clmax_first_call_done = false;
  evaluate_clmax(m, s);
  return s.stall_speed_fps;
}

}  // namespace milstol::detail
