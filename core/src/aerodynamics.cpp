#include "aerodynamics.hpp"

#include <cmath>

#include "milstol/constants.hpp"

namespace milstol::detail {
namespace {

bool thrust_coefficient_from_slot(const Model& m) {
  return m.configuration == Configuration::internally_blown_flap;
}

}  // namespace

void evaluate_clmax(const Model& m, FlightState& s) {
  const double rhos = half_rho_s(m, s);
  if (s.airspeed_fps <= 1.0) s.clmax_first_call_done = false;
  s.qs_lb = rhos * s.airspeed_fps * s.airspeed_fps;
  double ct = 0.0;
  if (s.clmax_first_call_done)
    ct = (thrust_coefficient_from_slot(m) ? s.slot_thrust_lb : s.gross_thrust_lb) / s.qs_lb;
  // Not through s.aero_rows: a few calls a run, at the stall alpha, would
  // only evict the rows the ground segments keep.
  s.clmax = m.aircraft.aero_table().lookup(m.stall_alpha_deg, ct, m.flap_stencil).cl;
  if (s.engine_mode == 2) s.clmax += m.aircraft.definition().engine_out_controls.delta_cl;
  if (s.clmax_first_call_done) return;
  s.clmax_first_call_done = true;
  s.stall_speed_fps = std::sqrt(s.weight_lb / (s.clmax * rhos));
}

void evaluate_lift_drag(const Model& m, FlightState& s) {
  const AircraftDefinition& d = m.aircraft.definition();
  s.thrust_alpha_rad = s.alpha_rad - m.wing_incidence_rad + m.thrust_incidence_rad;
  s.thrust_alpha_trig.at(s.thrust_alpha_rad);
  const double alpha_deg = s.alpha_rad * constants::degrees_per_radian;
  const bool at_rest = s.airspeed_fps <= 1.0;
  double ct = 0.0;
  if (!(at_rest || s.reverse_on))
    ct = (thrust_coefficient_from_slot(m) ? s.slot_thrust_lb : s.gross_thrust_lb) / s.qs_lb;
  const LiftDrag table = s.aero_rows.lookup(m.aircraft.aero_table(), m.flap_stencil, alpha_deg, ct);

  if (m.configuration == Configuration::externally_blown_flap && !s.reverse_on) {
    // The EBF data include the direct thrust; AEQFM adds it again, so take it out.
    s.cl = table.cl - ct * s.thrust_alpha_trig.sin();
    s.cd = table.cd + ct * s.thrust_alpha_trig.cos() + m.flat_plate_cd;
  } else if (at_rest && m.configuration == Configuration::internally_blown_flap && !s.reverse_on) {
    // Label 63: at rest the blown flap gives only the slot thrust's components.
    const double angle = s.alpha_rad + m.flap_deg * constants::radians_per_degree;
    s.lift_lb = s.slot_thrust_lb * std::sin(angle);
    s.drag_lb = s.slot_thrust_lb * std::cos(angle);
    return;
  } else {
    s.cl = table.cl;
    s.cd = table.cd + m.flat_plate_cd;
  }
  if (s.dumpers_on) {
    s.cl += d.lift_dumpers.delta_cl;
    s.cd += d.lift_dumpers.delta_cd;
  } else if (s.engine_mode == 2) {
    s.cl += d.engine_out_controls.delta_cl;
    s.cd += d.engine_out_controls.delta_cd;
  }
  s.lift_lb = s.cl * s.qs_lb;
  s.drag_lb = s.cd * s.qs_lb;
}

}  // namespace milstol::detail
