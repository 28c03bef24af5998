#include "propulsion.hpp"

#include <cmath>

#include "milstol/constants.hpp"

namespace milstol::detail {

void evaluate_thrust(const Model& m, FlightState& s) {
  const PropulsionTables& t = m.aircraft.propulsion_tables();
  const double scale = m.aircraft.definition().propulsion.scale;
  const double speed_kt = s.airspeed_fps * constants::knots_per_fps;
  // All tables share the airspeed breakpoints: one search serves them all.
  const Stencil at = t.max_gross_thrust_lb.axis().find(speed_kt);
  double ram_drag = at.apply(t.ram_drag_lb.y().data());
  double thrust = at.apply(t.max_gross_thrust_lb.y().data());
  const double windmill = at.apply(t.windmill_drag_lb.y().data());
  const double engines = s.engines_operating;

  if (s.reverse_on) {
    const double reverse = at.apply(t.reverse_thrust_lb.y().data());
    const double idle = at.apply(t.idle_gross_thrust_lb.y().data());
    if (s.engine_mode == 0) {
      ram_drag = std::abs(ram_drag * idle / thrust);
      thrust = idle * engines;
    } else if (s.engine_mode == 1) {
      thrust = reverse * (engines - 2.0) + idle * 2.0;
    } else {
      // Symmetric reversing with an engine out: an even number reverse.
      thrust = reverse * (2.0 * std::floor(engines / 2.0 + 0.0001)) + idle;
    }
    s.thrust_per_engine_lb = thrust;
    s.gross_thrust_lb = thrust * scale;
    s.ram_drag_lb = ram_drag * scale * engines;
    if (s.engine_mode == 2) s.ram_drag_lb += windmill * scale;
    s.slot_thrust_lb = 0.0;
    return;
  }

  double slot = 0.0;
  if (m.configuration == Configuration::internally_blown_flap) slot = at.apply(t.slot_thrust_lb.y().data());
  if (s.throttle != 1.0) {
    const double idle = at.apply(t.idle_gross_thrust_lb.y().data());
    const double ratio = (idle + s.throttle * (thrust - idle)) / thrust;
    thrust *= ratio;
    ram_drag *= ratio;
    slot *= ratio;
  }
  s.thrust_per_engine_lb = thrust;
  s.gross_thrust_lb = thrust * engines * scale;
  s.ram_drag_lb = ram_drag * engines * scale;
  if (s.engine_mode == 2) s.ram_drag_lb += windmill * scale;
  s.slot_thrust_lb = slot * engines * scale;
}

}  // namespace milstol::detail
