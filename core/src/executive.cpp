#include "executive.hpp"

#include <cmath>

#include "milstol/constants.hpp"

namespace milstol::detail {

FlightState start_run(const Model& m, const RunEnvironment& env) {
  const Conditions& c = env.conditions;
  FlightState s;
  set_altitude(m, s, c.runway_altitude_ft);
  s.headwind_fps = env.headwind_is_true ? env.headwind_kt * constants::fps_per_knot
                                        : env.headwind_kt * constants::fps_per_knot / std::sqrt(s.air.density_ratio);
  s.weight_lb = c.weight_lb;
  const PropulsionData& p = m.aircraft.definition().propulsion;
  s.engines_operating = p.engine_count;
  s.engine_mode = static_cast<int>(p.reverse_mode);
  return s;
}

FlightState start_run(const Model& m, const Conditions& conditions) {
  return start_run(m, resolve_environment(m.aircraft, conditions, RuleSet::milstol_1973, std::nullopt, 0.0));
}

}  // namespace milstol::detail
