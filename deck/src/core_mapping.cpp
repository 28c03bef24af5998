#include "core_mapping.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

namespace milstol::deck {
namespace {

AeroTableData aero_tables_from(const VariableStore& s) {
  const GroupSpec& g = aero_group;
  const auto count = [&](std::string_view name) { return static_cast<std::size_t>(s.integer(g, name)); };
  const std::size_t nx = count("NX"), ny = count("NY"), nz = count("NZ");
  AeroTableData t;
  t.alpha_deg = s.first(g, "XC", nx);
  t.thrust_coefficient = s.first(g, "YC", ny);
  t.flap_deg = s.first(g, "ZC", nz);
  t.lift_coefficient = s.first(g, "CLA", nx * ny * nz);
  t.drag_coefficient = s.first(g, "CDA", nx * ny * nz);
  return t;
}

PropulsionData propulsion_from(const VariableStore& s) {
  const GroupSpec& g = thrust_group;
  const std::size_t n = static_cast<std::size_t>(s.integer(g, "N"));
  const auto optional_table = [&](std::string_view name) {
    return s.given(g, name) ? s.first(g, name, n) : std::vector<double>{};
  };
  constexpr ReverseMode modes[] = {ReverseMode::none, ReverseMode::all_engines, ReverseMode::engine_out_symmetric};
  PropulsionData p;  // ENGNO, SCALE and NENG as loaded
  p.engine_count = s.real(g, "ENGNO", p.engine_count);
  p.scale = s.real(g, "SCALE", p.scale);
  p.thrust_incidence_deg = s.real(g, "THID");
  if (s.given(g, "NENG")) p.reverse_mode = modes[s.integer(g, "NENG")];  // 0..2, checked when read
  p.airspeed_kt = s.first(g, "VKS", n);
  p.max_gross_thrust_lb = s.first(g, "THST", n);
  p.ram_drag_lb = s.first(g, "RDRG", n);
  p.idle_gross_thrust_lb = s.first(g, "TIDL", n);
  p.slot_thrust_lb = optional_table("TSLT");
  p.reverse_thrust_lb = optional_table("TREV");
  p.windmill_drag_lb = optional_table("DWME");
  return p;
}

AlphaLimits alpha_limits_from(const VariableStore& s) {
  return {s.real(aero_group, "ACLMD"), s.real(aero_group, "ALPMX"), s.real(aero_group, "GALMX")};
}

}  // namespace

AtmosphereSpec atmosphere_from(const VariableStore& s) {
  constexpr DayType days[] = {DayType::standard, DayType::tropic, DayType::polar,
                              DayType::hot,      DayType::cold,   DayType::user_temperature};
  AtmosphereSpec a;
  a.day = days[s.integer(main_group, "IATM")];  // 0..5, checked when read
  if (a.day == DayType::user_temperature) a.temperature_F = s.real(main_group, "TEMP");  // 0 if never given
  return a;
}

TakeoffRules takeoff_rules_from(const VariableStore& s) {
  const GroupSpec& g = takeoff_group;
  TakeoffRules r;  // the DATA statements
  r.flap_deg = s.real(g, "DFLP", r.flap_deg);
  r.liftoff_speed_ratio = s.real(g, "VSC", r.liftoff_speed_ratio);
  r.liftoff_load_factor_increment = s.real(g, "DGLO", r.liftoff_load_factor_increment);
  r.rolling_friction = s.real(g, "RCOEF", r.rolling_friction);
  r.braking_friction = s.real(g, "BCOEF", r.braking_friction);
  r.vmcg_kt = s.real(g, "VMCGK", r.vmcg_kt);
  r.vmca_kt = s.real(g, "VMCAK", r.vmca_kt);
  r.rotation_rate_dps = s.real(g, "ROTATN", r.rotation_rate_dps);
  r.reaction_time_s = s.real(g, "TIMR", r.reaction_time_s);
  r.braking_delay_s = s.real(g, "TIMB", r.braking_delay_s);
  return r;
}

LandingRules landing_rules_from(const VariableStore& s) {
  const GroupSpec& g = landing_group;
  LandingRules r;  // the DATA statements
  r.flap_deg = s.real(g, "DFLP", r.flap_deg);
  r.obstacle_height_ft = s.real(g, "HFOB", r.obstacle_height_ft);
  r.rotation_rate_dps = s.real(g, "ROTATN", r.rotation_rate_dps);
  r.brake_delay_s = s.real(g, "TBRK", r.brake_delay_s);
  r.dumper_delay_s = s.real(g, "TSP", r.dumper_delay_s);
  r.reverse_delay_s = s.real(g, "TREV", r.reverse_delay_s);
  r.approach_speed_ratio = s.real(g, "APR", r.approach_speed_ratio);
  r.obstacle_load_factor_increment = s.real(g, "DGTH", r.obstacle_load_factor_increment);
  r.touchdown_load_factor_increment = s.real(g, "DGTD", r.touchdown_load_factor_increment);
  r.rolling_friction = s.real(g, "RCOEF", r.rolling_friction);
  r.braking_friction = s.real(g, "BCOEF", r.braking_friction);
  r.glide_slope_deg = s.real(g, "GAMMA", r.glide_slope_deg);
  r.max_sink_rate_fps = s.real(g, "RS", r.max_sink_rate_fps);
  r.vmcg_kt = s.real(g, "VMCGK", r.vmcg_kt);
  r.vmca_kt = s.real(g, "VMCAK", r.vmca_kt);
  return r;
}

AircraftDefinition aircraft_from(const VariableStore& s, const std::string& name) {
  const GroupSpec& g = aero_group;
  AircraftDefinition a;
  a.name = name;
  a.configuration = static_cast<Configuration>(s.integer(g, "JFIG"));
  a.wing_area_ft2 = s.real(g, "S");
  a.wing_span_ft = s.real(g, "BW");
  a.quarter_chord_height_ft = s.real(g, "C4HT");
  a.wing_incidence_deg = s.real(g, "WINCD");
  a.flat_plate_drag_area_ft2 = s.real(g, "FBP");
  a.lift_dumpers = {s.real(g, "DCLSP"), s.real(g, "DCDSP")};
  a.engine_out_controls = {s.real(g, "EODCL"), s.real(g, "EODCD")};
  a.takeoff_limits = a.landing_limits = alpha_limits_from(s);
  a.aero_tables = aero_tables_from(s);
  a.propulsion = propulsion_from(s);
  return a;
}

}  // namespace milstol::deck
