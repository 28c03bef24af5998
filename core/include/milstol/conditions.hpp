#pragma once
// What a run is asked: the conditions (namelist MAIN) and the ground rules of
// the takeoff (TAKEOF1, figure 1-1) and the landing (LAND1, figure 1-2). The
// defaults are the listing's DATA statements.
#include <vector>

#include "milstol/atmosphere.hpp"

namespace milstol {

struct Conditions {
  double weight_lb = 0.0;           // WT
  double runway_altitude_ft = 0.0;  // HF
  double headwind_kt = 0.0;         // VWK, knots equivalent airspeed
  AtmosphereSpec atmosphere;        // IATM, TEMF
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
};

// Throw InvalidInput naming the field ("weight_lb", "vmcg_kt") and the rule.
void validate(const Conditions& conditions);
void validate(const TakeoffRules& rules);
void validate(const LandingRules& rules);

}  // namespace milstol
