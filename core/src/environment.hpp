#pragma once
// What the runway and environment inputs amount to for one run of one phase:
// the pressure altitude and day, the headwind the equations see (after the
// rule set's wind factors), the slope, the braking on the reported surface.
// Without runway inputs it is exactly the 1973 conditions.
#include <optional>

#include "milstol/aircraft.hpp"
#include "milstol/conditions.hpp"
#include "milstol/results.hpp"
#include "surface_friction.hpp"

namespace milstol::detail {

struct RunEnvironment {
  Conditions conditions;  // normalized: runway_altitude_ft and atmosphere as the run uses them
  // The along-runway wind the run uses, after the factors: the 1973
  // headwind in equivalent knots, or a reported wind's component in true knots.
  double headwind_kt = 0.0;
  bool headwind_is_true = false;
  double slope_rad = 0.0;  // atan(slope / 100); 0 on a level runway
  Braking braking;         // the braking coefficient on the reported surface
  double dry_braking = 0;  // the same runway's, dry
  bool wet = false;        // the runway is not dry, for the rules
  std::optional<RunwayReport> report;  // present when any runway input or a rule set was given
};

RunEnvironment resolve_environment(const Aircraft& aircraft, const Conditions& conditions, RuleSet rules,
                                   const std::optional<WindFactors>& factors, double rules_braking_friction);

// The same runway reported dry: its braking and the rules that follow.
RunEnvironment dry_runway(const RunEnvironment& env);

// The factors a rule set applies unless told otherwise.
WindFactors default_wind_factors(RuleSet rules);

}  // namespace milstol::detail
