#include "flight_state.hpp"

#include <cmath>

#include "milstol/constants.hpp"

namespace milstol::detail {

Model::Model(const Aircraft& a, const AlphaLimits& limits, double flap, const AtmosphereSpec& atm)
    : aircraft(a),
      configuration(a.definition().configuration),
      wing_area_ft2(a.definition().wing_area_ft2),
      wing_incidence_rad(a.definition().wing_incidence_deg * constants::radians_per_degree),
      thrust_incidence_rad(a.definition().propulsion.thrust_incidence_deg * constants::radians_per_degree),
      stall_alpha_deg(limits.stall_alpha_deg),
      stall_alpha_rad(limits.stall_alpha_deg * constants::radians_per_degree),
      max_alpha_rad(limits.max_alpha_deg * constants::radians_per_degree),
      ground_contact_alpha_rad(limits.ground_contact_alpha_deg * constants::radians_per_degree),
      flat_plate_cd(a.definition().flat_plate_drag_area_ft2 / a.definition().wing_area_ft2),
      quarter_chord_height_ft(a.definition().quarter_chord_height_ft),
      flap_deg(flap),
      flap_stencil(a.aero_table().flap_stencil(flap)),
      atmosphere(atm) {}

void Model::set_runway(double slope_angle_rad, const Braking& runway_braking) {
  sloped = slope_angle_rad != 0.0;
  slope_rad = slope_angle_rad;
  slope_sin = std::sin(slope_angle_rad);
  slope_cos = std::cos(slope_angle_rad);
  braking = runway_braking;
}

Numerics Numerics::for_accuracy(const AccuracyOptions& accuracy) {
  Numerics n;
  if (accuracy.mode != Accuracy::converged) return n;
  n.converged = true;
  n.tolerance = accuracy.tolerance;
  // Tight enough that the trims and the stall speed contribute nothing the
  // integration tolerance could see; both iterations converge superlinearly.
  n.trim_tolerance_scale = 1e-5;
  n.stall_speed_tolerance = 1e-10;
  n.min_stall_steps = 40;
  n.balance_tolerance_ft = 0.01;
  n.max_balance_iterations = 50;
  return n;
}

void set_altitude(const Model& m, FlightState& s, double altitude_ft) {
  s.altitude_ft = altitude_ft;
  if (altitude_ft == s.air_altitude_ft) return;
  s.air = atmosphere(altitude_ft, m.atmosphere);
  s.air_altitude_ft = altitude_ft;
}

double half_rho_s(const Model& m, const FlightState& s) {
  return constants::half_sea_level_density * s.air.density_ratio * m.wing_area_ft2;
}

}  // namespace milstol::detail
