#include "milstol/conditions.hpp"
#include "milstol/solver.hpp"

#include "validation.hpp"

namespace milstol {

void validate(const Conditions& c) {
  check::positive(c.weight_lb, "weight_lb");
  if (c.weight_lb > 5.0e6) throw InvalidInput("weight_lb", "must be <= 5000000");
  check_altitude(c.runway_altitude_ft, c.atmosphere, "runway_altitude_ft");
  if (c.runway_altitude_ft > 40000.0) throw InvalidInput("runway_altitude_ft", "must be <= 40000 ft for a runway");
  check::within(c.headwind_kt, -50.0, 100.0, "headwind_kt");
  if (c.atmosphere.day == DayType::user_temperature)
    check::within(c.atmosphere.temperature_F, -100.0, 160.0, "atmosphere/temperature_F");
}

void validate(const TakeoffRules& r) {
  check::within(r.flap_deg, -90.0, 90.0, "flap_deg");
  check::positive(r.liftoff_speed_ratio, "liftoff_speed_ratio");
  check::within(r.liftoff_load_factor_increment, 0.0, 5.0, "liftoff_load_factor_increment");
  check::within(r.rolling_friction, 0.0, 1.0, "rolling_friction");
  check::within(r.braking_friction, 0.0, 1.0, "braking_friction");
  check::positive(r.vmcg_kt, "vmcg_kt");
  check::within(r.vmcg_kt, 0.0, 400.0, "vmcg_kt");
  check::within(r.vmca_kt, 0.0, 400.0, "vmca_kt");
  check::positive(r.rotation_rate_dps, "rotation_rate_dps");
  check::within(r.rotation_rate_dps, 0.0, 60.0, "rotation_rate_dps");
  check::within(r.reaction_time_s, 0.0, 60.0, "reaction_time_s");
  check::within(r.braking_delay_s, 0.0, 60.0, "braking_delay_s");
}

void validate(const LandingRules& r) {
  check::within(r.flap_deg, -90.0, 90.0, "flap_deg");
  check::positive(r.obstacle_height_ft, "obstacle_height_ft");
  check::within(r.obstacle_height_ft, 0.0, 2000.0, "obstacle_height_ft");
  check::positive(r.rotation_rate_dps, "rotation_rate_dps");
  check::within(r.rotation_rate_dps, 0.0, 60.0, "rotation_rate_dps");
  check::within(r.brake_delay_s, 0.0, 60.0, "brake_delay_s");
  check::within(r.dumper_delay_s, 0.0, 60.0, "dumper_delay_s");
  check::within(r.reverse_delay_s, 0.0, 60.0, "reverse_delay_s");
  check::positive(r.approach_speed_ratio, "approach_speed_ratio");
  check::within(r.approach_speed_ratio, 0.0, 5.0, "approach_speed_ratio");
  check::within(r.obstacle_load_factor_increment, 0.0, 5.0, "obstacle_load_factor_increment");
  check::within(r.touchdown_load_factor_increment, 0.0, 5.0, "touchdown_load_factor_increment");
  check::within(r.rolling_friction, 0.0, 1.0, "rolling_friction");
  check::within(r.braking_friction, 0.0, 1.0, "braking_friction");
  check::within(r.glide_slope_deg, -45.0, 0.0, "glide_slope_deg");
  if (!(r.glide_slope_deg < 0.0)) throw InvalidInput("glide_slope_deg", "must be < 0 (descending)");
  check::positive(r.max_sink_rate_fps, "max_sink_rate_fps");
  check::within(r.max_sink_rate_fps, 0.0, 100.0, "max_sink_rate_fps");
  check::within(r.vmcg_kt, 0.0, 400.0, "vmcg_kt");
  check::within(r.vmca_kt, 0.0, 400.0, "vmca_kt");
}

void validate(const AccuracyOptions& a) {
  if (a.mode != Accuracy::converged) return;
  check::finite(a.tolerance, "tolerance");
  if (a.tolerance < 1e-12 || a.tolerance > 1e-3) throw InvalidInput("tolerance", "must be between 1e-12 and 1e-3");
}

}  // namespace milstol
