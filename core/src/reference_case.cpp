// The report's sample deck (Table 4-7) with the two values its own output
// corrects: DCLSP = -2.0 (printed -2.8) and CL(alpha 8, CT 3, flap 60) = 5.647
// (printed 5.66), from AFFDL-TR-73-21 Vol III Book 2; docs/method.md ("Deck
// values the output corrects") gives the proof from Tables 4-8 and 4-9.
#include "milstol/reference_case.hpp"

namespace milstol::reference {

AircraftDefinition sample_aircraft() {
  AircraftDefinition a;
  a.name = "GE 13-F28 engine sample case, externally blown flap";
  a.configuration = Configuration::externally_blown_flap;
  a.wing_area_ft2 = 1550.0;
  a.lift_dumpers = {-2.0, 0.25};
  a.engine_out_controls = {-0.45, 0.06};
  a.takeoff_limits = {27.0, 20.0, 20.0};
  a.landing_limits = {24.0, 18.0, 20.0};
  AeroTableData& t = a.aero_tables;
  t.alpha_deg = {-4, 0, 4, 8, 12, 16, 20, 24, 28, 32};
  t.thrust_coefficient = {0, 1, 3, 5};
  t.flap_deg = {0, 30, 60, 80};
  t.lift_coefficient = {
      -0.25, 0.03, 0.35, 0.67, 0.99, 1.30, 1.62, 1.94, 2.25, 2.50,   //
      -0.35, 0.01, 0.34, 0.74, 1.14, 1.51, 1.91, 2.30, 2.70, 3.10,   //
      -0.75, -0.25, 0.33, 0.84, 1.39, 1.93, 2.47, 2.99, 3.52, 4.00,  //
      -1.00, -0.35, 0.31, 0.96, 1.63, 2.31, 2.98, 3.64, 4.31, 4.90,  //
      0.65, 1.19, 1.51, 1.83, 2.19, 2.52, 2.82, 3.09, 3.18, 3.00,    //
      0.95, 1.44, 1.96, 2.49, 3.01, 3.53, 4.05, 4.48, 4.65, 4.50,    //
      1.30, 1.98, 2.66, 3.38, 4.02, 4.72, 5.39, 6.07, 6.71, 7.10,    //
      1.50, 2.33, 3.14, 3.93, 4.73, 5.53, 6.28, 7.11, 7.87, 8.50,    //
      1.35, 1.65, 1.96, 2.28, 2.59, 2.90, 3.21, 3.50, 3.33, 3.00,    //
      2.50, 2.91, 3.37, 3.81, 4.29, 4.76, 5.18, 5.45, 5.26, 5.00,    //
      3.80, 4.43, 5.03, 5.647, 6.28, 6.83, 7.30, 7.65, 7.90, 8.00,   //
      4.80, 5.45, 6.12, 6.80, 7.48, 8.13, 8.87, 9.11, 9.42, 9.50,    //
      1.35, 1.65, 1.96, 2.28, 2.59, 2.90, 3.21, 3.50, 3.33, 3.00,    //
      2.50, 2.91, 3.37, 3.81, 4.29, 4.76, 5.18, 5.45, 5.26, 5.00,    //
      3.80, 4.43, 5.03, 5.66, 6.28, 6.83, 7.30, 7.65, 7.90, 8.00,    //
      4.80, 5.45, 6.12, 6.80, 7.48, 8.13, 8.87, 9.11, 9.42, 9.50,
  };
  t.drag_coefficient = {
      0.15, 0.15, 0.15, 0.16, 0.19, 0.20, 0.22, 0.26, 0.33, 0.45,            //
      -0.90, -0.90, -0.88, -0.85, -0.82, -0.78, -0.73, -0.67, -0.58, -0.40,  //
      -2.90, -2.90, -2.85, -2.83, -2.79, -2.73, -2.66, -2.55, -2.41, -2.10,  //
      -4.90, -4.90, -4.85, -4.83, -4.77, -4.68, -4.56, -4.43, -4.23, -3.90,  //
      0.21, 0.21, 0.24, 0.30, 0.38, 0.47, 0.58, 0.71, 0.91, 0.65,            //
      -0.42, -0.42, -0.36, -0.26, -0.12, 0.08, 0.32, 0.54, 0.83, 0.55,       //
      -2.02, -2.02, -1.95, -1.80, -1.57, -1.28, -0.93, -0.51, 0.01, 0.40,    //
      -3.02, -3.02, -2.96, -2.81, -2.57, -2.22, -1.89, -1.24, -0.56, 0.10,   //
      0.35, 0.35, 0.39, 0.45, 0.53, 0.63, 0.76, 0.94, 1.15, 0.65,            //
      0.34, 0.34, 0.46, 0.62, 0.83, 1.08, 1.37, 1.66, 1.85, 1.25,            //
      -0.40, -0.30, -0.05, 0.26, 0.63, 1.04, 1.47, 1.80, 2.13, 2.25,         //
      -0.80, -0.70, -0.38, 0.02, 0.49, 1.01, 1.48, 1.88, 2.20, 2.30,         //
      0.35, 0.35, 0.39, 0.45, 0.53, 0.63, 0.76, 0.94, 1.15, 0.65,            //
      0.34, 0.34, 0.46, 0.62, 0.83, 1.08, 1.37, 1.66, 1.85, 1.25,            //
      -0.40, -0.30, -0.05, 0.26, 0.63, 1.04, 1.47, 1.80, 2.13, 2.25,         //
      -0.80, -0.70, -0.38, 0.02, 0.49, 1.01, 1.48, 1.88, 2.20, 2.30,
  };
  PropulsionData& p = a.propulsion;
  p.engine_count = 4.0;
  p.scale = 1.0;
  p.thrust_incidence_deg = 0.0;
  p.reverse_mode = ReverseMode::all_engines;
  p.airspeed_kt = {0, 20, 40, 60, 80, 100, 120, 140, 160, 180, 200};
  p.max_gross_thrust_lb = {16480, 16600, 16735, 16893, 17098, 17400, 17707, 18029, 18378, 18773, 19269};
  p.ram_drag_lb = {0, 693, 1386, 2080, 2773, 3466, 4160, 4901, 5649, 6412, 7210};
  p.idle_gross_thrust_lb = {490, 370, 260, 155, 65, -30, -125, -210, -295, -370, -450};
  p.reverse_thrust_lb = {0, -3000, -6000, -7410, -7190, -6970, -6780, -6580, -6400, -6210, -6050};
  return a;
}

Conditions sample_conditions() {
  Conditions c;
  c.weight_lb = 135000.0;
  c.runway_altitude_ft = 2500.0;
  c.headwind_kt = 0.0;
  c.atmosphere.day = DayType::hot;
  return c;
}

TakeoffRules sample_takeoff_rules() {
  TakeoffRules r;
  r.liftoff_speed_ratio = 1.05;
  r.flap_deg = 25.0;
  r.rolling_friction = 0.1;
  r.braking_friction = 0.3;
  r.vmcg_kt = 65.0;
  r.vmca_kt = 85.0;
  r.rotation_rate_dps = 8.0;
  r.reaction_time_s = 1.0;
  r.braking_delay_s = 2.0;
  r.liftoff_load_factor_increment = 0.1;
  return r;
}

LandingRules sample_landing_rules() {
  LandingRules r;
  r.flap_deg = 50.0;
  r.obstacle_height_ft = 50.0;
  r.rotation_rate_dps = 8.0;
  r.brake_delay_s = 2.0;
  r.dumper_delay_s = 2.0;
  r.reverse_delay_s = 2.0;
  r.approach_speed_ratio = 1.1;
  r.obstacle_load_factor_increment = 0.3;
  r.touchdown_load_factor_increment = 0.15;
  r.rolling_friction = 0.1;
  r.braking_friction = 0.3;
  r.glide_slope_deg = -7.5;
  r.max_sink_rate_fps = 12.0;
  return r;
}

}  // namespace milstol::reference
