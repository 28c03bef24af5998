#include "environment.hpp"

#include <algorithm>
#include <cmath>

#include "milstol/atmosphere.hpp"

namespace milstol::detail {

WindFactors default_wind_factors(RuleSet rules) {
  // FAR 25.105(d)(1): not more than 50 % of a headwind, not less than 150 % of a tailwind.
  return rules == RuleSet::far_25 ? WindFactors{0.5, 1.5} : WindFactors{1.0, 1.0};
}

RunEnvironment dry_runway(const RunEnvironment& env) {
  RunEnvironment dry = env;
  dry.braking = Braking{env.dry_braking};
  dry.wet = false;
  return dry;
}

RunEnvironment resolve_environment(const Aircraft& aircraft, const Conditions& conditions, RuleSet rules,
                                   const std::optional<WindFactors>& factors, double rules_braking_friction) {
  RunEnvironment env;
  env.conditions = normalized(conditions);
  const Conditions& c = env.conditions;
  const std::optional<Surface> surface = c.runway ? c.runway->surface : std::nullopt;
  const SurfaceBraking braking = surface_braking(aircraft.definition(), surface, rules_braking_friction);
  env.braking = braking.braking;
  env.dry_braking = braking.dry_coefficient;
  env.wet = braking.wet;

  const WindFactors f = factors.value_or(default_wind_factors(rules));
  std::optional<WindComponents> wind;
  double along_kt = c.headwind_kt;
  if (c.wind) {
    wind = wind_components(*c.wind, *c.runway->heading_deg);
    along_kt = wind->headwind_kt;
    env.headwind_is_true = true;
  }
  const double factor = along_kt >= 0.0 ? f.headwind : f.tailwind;
  env.headwind_kt = factor == 1.0 ? along_kt : along_kt * factor;

  const double slope_percent = c.runway ? c.runway->slope_percent : 0.0;
  if (slope_percent != 0.0) env.slope_rad = std::atan(slope_percent / 100.0);

  const bool any_input = c.runway || c.wind || conditions.field || conditions.temperature ||
                         rules != RuleSet::milstol_1973 || factors;
  if (!any_input) return env;
  RunwayReport r;
  r.pressure_altitude_ft = c.runway_altitude_ft;
  r.temperature_F = atmosphere(c.runway_altitude_ft, c.atmosphere).temperature_F;
  r.slope_percent = slope_percent;
  r.wind = wind;
  r.headwind_used_kt = env.headwind_kt;
  r.headwind_is_true = env.headwind_is_true;
  const std::optional<double>& limit = aircraft.definition().max_crosswind_kt;
  if (limit) {
    r.crosswind_limit_kt = limit;
    const double crosswind = wind ? std::max(std::abs(wind->crosswind_kt), std::abs(wind->gust_crosswind_kt)) : 0.0;
    r.crosswind_within_limit = crosswind <= *limit;
  }
  r.braking_source = braking.source;
  r.braking_friction = braking.braking.coefficient;
  r.wet_braking_curve = braking.braking.wet_curve;
  r.tire_pressure_psi = braking.braking.tire_pressure_psi;
  r.antiskid_efficiency = braking.braking.antiskid_efficiency;
  r.wet = braking.wet;
  if (c.runway) {
    const DeclaredDistances& d = c.runway->distances;
    r.takeoff_run_available_ft = d.takeoff_run_available_ft;
    r.takeoff_distance_available_ft = d.takeoff_distance_available_ft();
    r.accelerate_stop_distance_available_ft = d.accelerate_stop_distance_available_ft();
    r.landing_distance_available_ft = d.landing_distance_available_ft;
  }
  env.report = r;
  return env;
}

}  // namespace milstol::detail
