#pragma once
// What a run is asked: the conditions (namelist MAIN) and the ground rules of
// the takeoff (TAKEOF1, figure 1-1) and the landing (LAND1, figure 1-2). The
// defaults are the listing's DATA statements. The runway, wind, field and
// temperature inputs and the rule-set choices are ours; absent, each leaves
// the 1973 behaviour (docs/method.md, "Runway and environment", "Rule sets").
#include <optional>
#include <vector>

#include "milstol/atmosphere.hpp"
#include "milstol/rule_set.hpp"
#include "milstol/runway.hpp"

namespace milstol {

struct Conditions {
  double weight_lb = 0.0;           // WT
  double runway_altitude_ft = 0.0;  // HF
  double headwind_kt = 0.0;         // VWK, knots equivalent airspeed
  AtmosphereSpec atmosphere;        // IATM, TEMF
  // The runway: declared distances, slope, surface, heading.
  std::optional<Runway> runway = std::nullopt;
  // A reported wind, resolved on runway->heading_deg (then headwind_kt must be 0).
  std::optional<Wind> wind = std::nullopt;
  // Field elevation and altimeter setting: the runway's pressure altitude
  // computed from them (then runway_altitude_ft must be 0).
  std::optional<FieldPressure> field = std::nullopt;
  // The outside air temperature, deg F or C: a user-temperature day (then
  // atmosphere.day must be left standard).
  std::optional<Temperature> temperature = std::nullopt;
};

struct TakeoffRules {
  double flap_deg = 25.0;                       // DFLP
  double liftoff_speed_ratio = 1.05;            // VSC, VLOF / VMCA
  double liftoff_load_factor_increment = 0.10;  // DGLO
  double rolling_friction = 0.10;               // RCOEF
  double braking_friction = 0.30;               // BCOEF
  double vmcg_kt = 0.0;                         // VMCGK (required, > 0)
  double vmca_kt = 0.0;                         // VMCAK
  double rotation_rate_dps = 8.0;               // ROTATN
  double reaction_time_s = 1.0;                 // TIMR
  double braking_delay_s = 2.0;                 // TIMB, after the reaction time

  // Beyond the 1973 program; the defaults are its behaviour.
  RuleSet standard = RuleSet::milstol_1973;
  // The height the continued takeoff is carried to past liftoff. Under
  // milstol-1973 the takeoff ends at liftoff unless one is given (50 ft is
  // the military screen); under far-25 it defaults to 35 ft, 15 ft on a wet
  // runway (FAR 25.113).
  std::optional<double> screen_height_ft = std::nullopt;
  // Default: 1 and 1 under milstol-1973, 0.5 and 1.5 under far-25.
  std::optional<WindFactors> wind_factors = std::nullopt;
  // The attitude the pitch law holds after liftoff; default: the steady
  // climb attitude at the liftoff speed (docs/method.md, "Past liftoff").
  std::optional<double> climb_attitude_deg = std::nullopt;
  // far-25 only.
  V1Selection v1 = {};
  std::optional<RotationSpeed> rotation_speed = std::nullopt;
  double v2_stall_margin = 1.13;  // FAR 25.107(b)(1): 1.13, or 1.08 with powered lift
};

struct LandingRules {
  double flap_deg = 60.0;                         // DFLP
  double obstacle_height_ft = 50.0;               // HFOB
  double rotation_rate_dps = 8.0;                 // ROTATN
  double brake_delay_s = 2.0;                     // TBRK
  double dumper_delay_s = 2.0;                    // TSP
  double reverse_delay_s = 2.0;                   // TREV
  double approach_speed_ratio = 1.10;             // APR
  double obstacle_load_factor_increment = 0.30;   // DGTH
  double touchdown_load_factor_increment = 0.15;  // DGTD
  double rolling_friction = 0.10;                 // RCOEF
  double braking_friction = 0.30;                 // BCOEF
  double glide_slope_deg = -7.5;                  // GAMMA
  double max_sink_rate_fps = 10.0;                // RS
  double vmcg_kt = 0.0;                           // VMCGK
  double vmca_kt = 0.0;                           // VMCAK

  // Beyond the 1973 program; the defaults are its behaviour.
  RuleSet standard = RuleSet::milstol_1973;
  std::optional<WindFactors> wind_factors = std::nullopt;  // as the takeoff's (FAR 25.125(f))
  // far-25 only.
  std::optional<Flare> flare = std::nullopt;
  double vref_stall_margin = 1.23;  // FAR 25.125(b)(2)(i)
};

// Throw InvalidInput naming the field ("weight_lb", "vmcg_kt") and the rule.
void validate(const Conditions& conditions);
// The same conditions with the field pressure and the temperature, when
// given, expressed as runway_altitude_ft and a user-temperature day (what
// the 1973 inputs would have said); the identity without them.
Conditions normalized(const Conditions& conditions);
void validate(const TakeoffRules& rules);
void validate(const LandingRules& rules);

}  // namespace milstol
