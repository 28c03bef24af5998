#include "milstol/api/wire.hpp"

#include <cmath>
#include <stdexcept>

#include "json_reader.hpp"
#include "wire_number.hpp"
#include "milstol/errors.hpp"

namespace milstol::api {
namespace {

constexpr size_t max_axis_points = 64;
constexpr size_t max_aero_cells = 40000;
constexpr size_t max_propulsion_points = 256;
constexpr size_t max_name_length = 200;

template <typename Enum, size_t N>
Enum parse_enum(const std::string& text, const std::pair<Enum, const char*> (&names)[N], const std::string& pointer) {
  std::string allowed;
  for (const auto& [value, name] : names) {
    if (text == name) return value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(name);
  }
  throw invalid_field(pointer, "must be one of " + allowed);
}

template <typename Enum, size_t N>
const char* enum_name(Enum value, const std::pair<Enum, const char*> (&names)[N]) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  return "unknown";
}

constexpr std::pair<Configuration, const char*> configuration_names[] = {
    {Configuration::mechanical_flap_vectored_thrust, "mechanical_flap_vectored_thrust"},
    {Configuration::externally_blown_flap, "externally_blown_flap"},
    {Configuration::internally_blown_flap, "internally_blown_flap"},
};
constexpr std::pair<ReverseMode, const char*> reverse_mode_names[] = {
    {ReverseMode::none, "none"},
    {ReverseMode::all_engines, "all_engines"},
    {ReverseMode::engine_out_symmetric, "engine_out_symmetric"},
};
constexpr std::pair<DayType, const char*> day_names[] = {
    {DayType::standard, "standard"}, {DayType::tropic, "tropic"}, {DayType::polar, "polar"},
    {DayType::hot, "hot"},           {DayType::cold, "cold"},     {DayType::user_temperature, "temperature"},
};
constexpr std::pair<HistoryDetail, const char*> history_names[] = {
    {HistoryDetail::none, "none"}, {HistoryDetail::conditions, "conditions"}, {HistoryDetail::all, "all"}};
constexpr std::pair<Accuracy, const char*> accuracy_names[] = {{Accuracy::faithful, "faithful"},
                                                              {Accuracy::converged, "converged"}};

// Runs a core validator and reports its complaint under `pointer`.
template <typename F>
void validated(const std::string& pointer, F&& check) {
  try {
    check();
  } catch (const InvalidInput& e) {
    throw invalid_field(pointer + "/" + e.field(), e.rule());
  }
}

AlphaLimits parse_limits(ObjectReader& parent, const char* key) {
  if (!parent.has(key)) throw invalid_field(parent.pointer_of(key), "is required");
  ObjectReader r(parent.raw(key), parent.pointer_of(key));
  AlphaLimits l;
  l.stall_alpha_deg = r.required_number("stall_alpha_deg");
  l.max_alpha_deg = r.required_number("max_alpha_deg");
  l.ground_contact_alpha_deg = r.required_number("ground_contact_alpha_deg");
  r.finish();
  return l;
}

CoefficientIncrement parse_increment(ObjectReader& parent, const char* key) {
  ObjectReader r(parent.raw(key), parent.pointer_of(key));
  CoefficientIncrement inc;
  inc.delta_cl = r.number("delta_cl", 0.0);
  inc.delta_cd = r.number("delta_cd", 0.0);
  r.finish();
  return inc;
}

CoefficientIncrement optional_increment(ObjectReader& parent, const char* key) {
  return parent.has(key) ? parse_increment(parent, key) : CoefficientIncrement{};
}

AeroTableData parse_aero_tables(ObjectReader& parent) {
  if (!parent.has("aero_tables")) throw invalid_field(parent.pointer_of("aero_tables"), "is required");
  ObjectReader r(parent.raw("aero_tables"), parent.pointer_of("aero_tables"));
  AeroTableData t;
  t.alpha_deg = r.numbers("alpha_deg", true, max_axis_points);
  t.thrust_coefficient = r.numbers("thrust_coefficient", true, max_axis_points);
  t.flap_deg = r.numbers("flap_deg", true, max_axis_points);
  t.lift_coefficient = r.numbers("lift_coefficient", true, max_aero_cells);
  t.drag_coefficient = r.numbers("drag_coefficient", true, max_aero_cells);
  r.finish();
  return t;
}

PropulsionData parse_propulsion(ObjectReader& parent) {
  if (!parent.has("propulsion")) throw invalid_field(parent.pointer_of("propulsion"), "is required");
  ObjectReader r(parent.raw("propulsion"), parent.pointer_of("propulsion"));
  PropulsionData p;
  p.engine_count = r.number("engine_count", p.engine_count);
  p.scale = r.number("scale", p.scale);
  p.thrust_incidence_deg = r.number("thrust_incidence_deg", 0.0);
  if (r.has("reverse_mode"))
    p.reverse_mode = parse_enum(r.string("reverse_mode", "", 40), reverse_mode_names, r.pointer_of("reverse_mode"));
  p.airspeed_kt = r.numbers("airspeed_kt", true, max_propulsion_points);
  p.max_gross_thrust_lb = r.numbers("max_gross_thrust_lb", true, max_propulsion_points);
  p.ram_drag_lb = r.numbers("ram_drag_lb", true, max_propulsion_points);
  p.idle_gross_thrust_lb = r.numbers("idle_gross_thrust_lb", true, max_propulsion_points);
  p.slot_thrust_lb = r.numbers("slot_thrust_lb", false, max_propulsion_points);
  p.reverse_thrust_lb = r.numbers("reverse_thrust_lb", false, max_propulsion_points);
  p.windmill_drag_lb = r.numbers("windmill_drag_lb", false, max_propulsion_points);
  r.finish();
  return p;
}

}  // namespace

const char* to_string(Configuration c) { return enum_name(c, configuration_names); }
const char* to_string(DayType d) { return enum_name(d, day_names); }

AircraftDefinition parse_aircraft(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  AircraftDefinition a;
  a.name = r.string("name", "", max_name_length);
  if (!r.has("configuration")) throw invalid_field(r.pointer_of("configuration"), "is required");
  a.configuration =
      parse_enum(r.string("configuration", "", 60), configuration_names, r.pointer_of("configuration"));
  a.wing_area_ft2 = r.required_number("wing_area_ft2");
  a.wing_span_ft = r.number("wing_span_ft", 0.0);
  a.quarter_chord_height_ft = r.number("quarter_chord_height_ft", 0.0);
  a.wing_incidence_deg = r.number("wing_incidence_deg", 0.0);
  a.flat_plate_drag_area_ft2 = r.number("flat_plate_drag_area_ft2", 0.0);
  a.lift_dumpers = optional_increment(r, "lift_dumpers");
  a.engine_out_controls = optional_increment(r, "engine_out_controls");
  a.takeoff_limits = parse_limits(r, "takeoff_limits");
  a.landing_limits = parse_limits(r, "landing_limits");
  a.aero_tables = parse_aero_tables(r);
  a.propulsion = parse_propulsion(r);
  r.finish();
  validated(pointer, [&] { validate(a); });
  return a;
}

AtmosphereSpec parse_atmosphere(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  AtmosphereSpec a;
  a.day = parse_enum(r.string("day", "standard", 40), day_names, r.pointer_of("day"));
  if (a.day == DayType::user_temperature) {
    a.temperature_F = r.required_number("temperature_F");
  } else if (r.has("temperature_F")) {
    throw invalid_field(r.pointer_of("temperature_F"), "is only for \"day\": \"temperature\"");
  }
  r.finish();
  return a;
}

namespace {

// `weight_rule` empty: the weight is required; else it is refused with that rule.
Conditions read_conditions(const json& j, const std::string& pointer, const std::string& weight_rule) {
  ObjectReader r(j, pointer);
  Conditions c;
  if (weight_rule.empty()) c.weight_lb = r.required_number("weight_lb");
  else if (r.has("weight_lb")) throw invalid_field(r.pointer_of("weight_lb"), weight_rule);
  c.runway_altitude_ft = r.number("runway_altitude_ft", 0.0);
  c.headwind_kt = r.number("headwind_kt", 0.0);
  if (r.has("atmosphere")) c.atmosphere = parse_atmosphere(r.raw("atmosphere"), r.pointer_of("atmosphere"));
  r.finish();
  Conditions checked = c;
  if (!weight_rule.empty()) checked.weight_lb = 1.0;  // any valid weight: the rest is checked
  validated(pointer, [&] { validate(checked); });
  return c;
}

}  // namespace

Conditions parse_conditions(const json& j, const std::string& pointer) { return read_conditions(j, pointer, ""); }

Conditions parse_conditions_without_weight(const json& j, const std::string& pointer, const std::string& weight_rule) {
  return read_conditions(j, pointer, weight_rule);
}

TakeoffRules parse_takeoff_rules(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  TakeoffRules t;
  t.flap_deg = r.number("flap_deg", t.flap_deg);
  t.liftoff_speed_ratio = r.number("liftoff_speed_ratio", t.liftoff_speed_ratio);
  t.liftoff_load_factor_increment = r.number("liftoff_load_factor_increment", t.liftoff_load_factor_increment);
  t.rolling_friction = r.number("rolling_friction", t.rolling_friction);
  t.braking_friction = r.number("braking_friction", t.braking_friction);
  t.vmcg_kt = r.required_number("vmcg_kt");
  t.vmca_kt = r.number("vmca_kt", t.vmca_kt);
  t.rotation_rate_dps = r.number("rotation_rate_dps", t.rotation_rate_dps);
  t.reaction_time_s = r.number("reaction_time_s", t.reaction_time_s);
  t.braking_delay_s = r.number("braking_delay_s", t.braking_delay_s);
  r.finish();
  validated(pointer, [&] { validate(t); });
  return t;
}

LandingRules parse_landing_rules(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  LandingRules l;
  l.flap_deg = r.number("flap_deg", l.flap_deg);
  l.obstacle_height_ft = r.number("obstacle_height_ft", l.obstacle_height_ft);
  l.rotation_rate_dps = r.number("rotation_rate_dps", l.rotation_rate_dps);
  l.brake_delay_s = r.number("brake_delay_s", l.brake_delay_s);
  l.dumper_delay_s = r.number("dumper_delay_s", l.dumper_delay_s);
  l.reverse_delay_s = r.number("reverse_delay_s", l.reverse_delay_s);
  l.approach_speed_ratio = r.number("approach_speed_ratio", l.approach_speed_ratio);
  l.obstacle_load_factor_increment = r.number("obstacle_load_factor_increment", l.obstacle_load_factor_increment);
  l.touchdown_load_factor_increment =
      r.number("touchdown_load_factor_increment", l.touchdown_load_factor_increment);
  l.rolling_friction = r.number("rolling_friction", l.rolling_friction);
  l.braking_friction = r.number("braking_friction", l.braking_friction);
  l.glide_slope_deg = r.number("glide_slope_deg", l.glide_slope_deg);
  l.max_sink_rate_fps = r.number("max_sink_rate_fps", l.max_sink_rate_fps);
  l.vmcg_kt = r.number("vmcg_kt", l.vmcg_kt);
  l.vmca_kt = r.number("vmca_kt", l.vmca_kt);
  r.finish();
  validated(pointer, [&] { validate(l); });
  return l;
}

HistoryOptions parse_history_options(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  HistoryOptions h;
  h.detail = parse_enum(r.string("history", "none", 20), history_names, r.pointer_of("history"));
  h.interval_s = r.number("history_interval_s", 0.0);
  if (h.interval_s < 0.0 || h.interval_s > 100.0)
    throw invalid_field(r.pointer_of("history_interval_s"), "must be between 0 and 100");
  r.finish();
  return h;
}

AccuracyOptions parse_accuracy(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  AccuracyOptions a;
  a.mode = parse_enum(r.string("mode", "faithful", 20), accuracy_names, r.pointer_of("mode"));
  if (a.mode == Accuracy::converged) {
    a.tolerance = r.number("tolerance", a.tolerance);
  } else if (r.has("tolerance")) {
    throw invalid_field(r.pointer_of("tolerance"), "is only for \"mode\": \"converged\"");
  }
  r.finish();
  validated(pointer, [&] { validate(a); });
  return a;
}

json to_json(const AccuracyOptions& a) {
  json j{{"mode", enum_name(a.mode, accuracy_names)}};
  if (a.mode == Accuracy::converged) j["tolerance"] = a.tolerance;
  return j;
}

SensitivitySteps parse_sensitivity_steps(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  SensitivitySteps s;
  const auto step = [&r](const char* key, double fallback) {
    const double v = r.number(key, fallback);
    if (!(v > 0.0)) throw invalid_field(r.pointer_of(key), "must be > 0");
    return v;
  };
  s.weight_lb = step("weight_lb", s.weight_lb);
  s.altitude_ft = step("runway_altitude_ft", s.altitude_ft);
  s.temperature_F = step("temperature_F", s.temperature_F);
  s.headwind_kt = step("headwind_kt", s.headwind_kt);
  r.finish();
  return s;
}

json to_json(const SensitivitySteps& s) {
  return {{"weight_lb", s.weight_lb},
          {"runway_altitude_ft", s.altitude_ft},
          {"temperature_F", s.temperature_F},
          {"headwind_kt", s.headwind_kt}};
}

json to_json(const HistoryOptions& h) {
  return {{"history", enum_name(h.detail, history_names)}, {"history_interval_s", h.interval_s}};
}

json to_json(const AircraftDefinition& a) {
  auto limits = [](const AlphaLimits& l) {
    return json{{"stall_alpha_deg", l.stall_alpha_deg},
                {"max_alpha_deg", l.max_alpha_deg},
                {"ground_contact_alpha_deg", l.ground_contact_alpha_deg}};
  };
  auto increment = [](const CoefficientIncrement& i) { return json{{"delta_cl", i.delta_cl}, {"delta_cd", i.delta_cd}}; };
  const AeroTableData& t = a.aero_tables;
  const PropulsionData& p = a.propulsion;
  return json{
      {"name", a.name},
      {"configuration", to_string(a.configuration)},
      {"wing_area_ft2", a.wing_area_ft2},
      {"wing_span_ft", a.wing_span_ft},
      {"quarter_chord_height_ft", a.quarter_chord_height_ft},
      {"wing_incidence_deg", a.wing_incidence_deg},
      {"flat_plate_drag_area_ft2", a.flat_plate_drag_area_ft2},
      {"lift_dumpers", increment(a.lift_dumpers)},
      {"engine_out_controls", increment(a.engine_out_controls)},
      {"takeoff_limits", limits(a.takeoff_limits)},
      {"landing_limits", limits(a.landing_limits)},
      {"aero_tables",
       {{"alpha_deg", t.alpha_deg},
        {"thrust_coefficient", t.thrust_coefficient},
        {"flap_deg", t.flap_deg},
        {"lift_coefficient", t.lift_coefficient},
        {"drag_coefficient", t.drag_coefficient}}},
      {"propulsion",
       {{"engine_count", p.engine_count},
        {"scale", p.scale},
        {"thrust_incidence_deg", p.thrust_incidence_deg},
        {"reverse_mode", enum_name(p.reverse_mode, reverse_mode_names)},
        {"airspeed_kt", p.airspeed_kt},
        {"max_gross_thrust_lb", p.max_gross_thrust_lb},
        {"ram_drag_lb", p.ram_drag_lb},
        {"idle_gross_thrust_lb", p.idle_gross_thrust_lb},
        {"slot_thrust_lb", p.slot_thrust_lb},
        {"reverse_thrust_lb", p.reverse_thrust_lb},
        {"windmill_drag_lb", p.windmill_drag_lb}}},
  };
}

json to_json(const AtmosphereSpec& a) {
  json j{{"day", to_string(a.day)}};
  if (a.day == DayType::user_temperature) j["temperature_F"] = a.temperature_F;
  return j;
}

json to_json(const Conditions& c) {
  return {{"weight_lb", c.weight_lb},
          {"runway_altitude_ft", c.runway_altitude_ft},
          {"headwind_kt", c.headwind_kt},
          {"atmosphere", to_json(c.atmosphere)}};
}

json to_json_without_weight(const Conditions& c) {
  json j = to_json(c);
  j.erase("weight_lb");
  return j;
}

json to_json(const TakeoffRules& t) {
  return {{"flap_deg", t.flap_deg},
          {"liftoff_speed_ratio", t.liftoff_speed_ratio},
          {"liftoff_load_factor_increment", t.liftoff_load_factor_increment},
          {"rolling_friction", t.rolling_friction},
          {"braking_friction", t.braking_friction},
          {"vmcg_kt", t.vmcg_kt},
          {"vmca_kt", t.vmca_kt},
          {"rotation_rate_dps", t.rotation_rate_dps},
          {"reaction_time_s", t.reaction_time_s},
          {"braking_delay_s", t.braking_delay_s}};
}

json to_json(const LandingRules& l) {
  return {{"flap_deg", l.flap_deg},
          {"obstacle_height_ft", l.obstacle_height_ft},
          {"rotation_rate_dps", l.rotation_rate_dps},
          {"brake_delay_s", l.brake_delay_s},
          {"dumper_delay_s", l.dumper_delay_s},
          {"reverse_delay_s", l.reverse_delay_s},
          {"approach_speed_ratio", l.approach_speed_ratio},
          {"obstacle_load_factor_increment", l.obstacle_load_factor_increment},
          {"touchdown_load_factor_increment", l.touchdown_load_factor_increment},
          {"rolling_friction", l.rolling_friction},
          {"braking_friction", l.braking_friction},
          {"glide_slope_deg", l.glide_slope_deg},
          {"max_sink_rate_fps", l.max_sink_rate_fps},
          {"vmcg_kt", l.vmcg_kt},
          {"vmca_kt", l.vmca_kt}};
}

json to_json(const Warning& w) {
  return {{"code", w.code}, {"severity", milstol::to_string(w.severity)}, {"message", w.message}};
}

namespace {

json warnings_json(const std::vector<Warning>& warnings) {
  json out = json::array();
  for (const Warning& w : warnings) out.push_back(to_json(w));
  return out;
}

using detail::number;

json history_json(const std::vector<HistoryRow>& rows, const HistoryOptions& options, const json& segment_names) {
  static const json columns = {"segment", "iteration", "integration_step", "time_s", "distance_ft", "height_ft",
                               "airspeed_kt", "rate_of_climb_fpm", "theta_deg", "alpha_deg", "gamma_deg",
                               "theta_dot_dps", "normal_accel_fps2", "tangential_accel_fps2", "cl", "cd",
                               "lift_lb", "drag_lb", "thrust_lb", "thrust_alpha_deg", "throttle", "altitude_ft",
                               "flap_deg", "weight_lb"};
  json out_rows = json::array();
  double last_kept_s = 0.0;
  int last_segment = -1;
  for (const HistoryRow& r : rows) {
    if (r.integration_step) {
      if (options.detail != HistoryDetail::all) continue;
      const bool new_segment = r.segment != last_segment;
      if (!new_segment && std::abs(r.time_s - last_kept_s) < options.interval_s) continue;
      last_kept_s = r.time_s;
      last_segment = r.segment;
    } else {
      last_segment = -1;
    }
    json row = {r.segment, r.iteration, r.integration_step};
    for (double v : {r.time_s, r.distance_ft, r.height_ft, r.airspeed_kt, r.rate_of_climb_fpm, r.theta_deg,
                     r.alpha_deg, r.gamma_deg, r.theta_dot_dps, r.normal_accel_fps2, r.tangential_accel_fps2, r.cl,
                     r.cd, r.lift_lb, r.drag_lb, r.thrust_lb, r.thrust_alpha_deg, r.throttle, r.altitude_ft,
                     r.flap_deg, r.weight_lb})
      row.push_back(number(v));
    out_rows.push_back(std::move(row));
  }
  return {{"columns", columns}, {"segments", segment_names}, {"rows", std::move(out_rows)}};
}

}  // namespace

json to_json(const TakeoffResult& r, const HistoryOptions& history) {
  const bool balanced = r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg;
  json j{
      {"status", milstol::to_string(r.status)},
      {"balanced", balanced},
      {"v1_kt", r.v1_kt},
      {"vr_kt", r.vr_kt},
      {"vlof_kt", r.vlof_kt},
      {"vstall_kt", r.vstall_kt},
      {"vmcg_kt", r.vmcg_kt},
      {"vmca_kt", r.vmca_kt},
      {"balanced_field_length_ft", r.balanced_field_length_ft},
      {"continued_distance_ft", r.continued_distance_ft},
      {"continued_time_s", r.continued_time_s},
      {"aborted_distance_ft", r.aborted_distance_ft},
      {"aborted_time_s", r.aborted_time_s},
      {"segments",
       {{"ground_run_to_v1_ft", r.ground_run_to_v1_ft},
        {"ground_run_to_v1_s", r.ground_run_to_v1_s},
        {"v1_to_vr_ft", r.v1_to_vr_ft},
        {"v1_to_vr_s", r.v1_to_vr_s},
        {"rotation_ft", r.rotation_ft},
        {"rotation_s", r.rotation_s},
        {"stop_from_v1_ft", r.stop_from_v1_ft},
        {"stop_from_v1_s", r.stop_from_v1_s}}},
      {"balance_iterations", r.balance_iterations},
      {"liftoff",
       {{"alpha_deg", r.liftoff_alpha_deg},
        {"cl", r.liftoff_cl},
        {"cd", r.liftoff_cd},
        {"speed_factor", r.liftoff_speed_factor},
        {"speed_reference", r.liftoff_speed_set_by_stall ? "vstall" : "vmca"},
        {"climb_rate_available_fpm", r.climb_rate_at_liftoff_fpm}}},
      {"stall_iterations", r.stall_iterations},
      {"warnings", warnings_json(r.warnings)},
  };
  if (history.detail != HistoryDetail::none) {
    static const json names = {{"1", "liftoff alpha"},
                               {"2", "VLO increased to avoid ground contact"},
                               {"3", "R/C available at liftoff, one engine out"},
                               {"4", "VLO to VR integration step"},
                               {"5", "conditions after VLO to VR"},
                               {"6", "VR to V1 integration step"},
                               {"7", "conditions after VR to V1"},
                               {"8", "V1 to stop integration step"},
                               {"9", "conditions after V1 to stop"},
                               {"10", "V=0 to V1 integration step"},
                               {"11", "conditions after the ground run to V1"}};
    j["history"] = history_json(r.history, history, names);
  }
  return j;
}

json to_json(const LandingResult& r, const HistoryOptions& history) {
  json j{
      {"status", milstol::to_string(r.status)},
      {"approach_speed_kt", r.approach_speed_kt},
      {"stall_speed_kt", r.stall_speed_kt},
      {"approach_speed_factor", r.approach_speed_factor},
      {"glide_slope_deg", r.glide_slope_deg},
      {"touchdown",
       {{"alpha_deg", r.touchdown_alpha_deg},
        {"theta_deg", r.touchdown_theta_deg},
        {"sink_rate_fpm", r.touchdown_sink_rate_fpm},
        {"throttle", r.touchdown_throttle},
        {"climb_rate_available_fpm", r.climb_rate_available_touchdown_fpm}}},
      {"obstacle",
       {{"alpha_deg", r.obstacle_alpha_deg}, {"climb_rate_available_fpm", r.climb_rate_available_obstacle_fpm}}},
      {"air_distance_ft", r.air_distance_ft},
      {"air_time_s", r.air_time_s},
      {"ground_distance_ft", r.ground_distance_ft},
      {"ground_time_s", r.ground_time_s},
      {"total_distance_ft", r.total_distance_ft},
      {"total_time_s", r.total_time_s},
      {"segments",
       {{"nosedown_distance_ft", r.nosedown_distance_ft},
        {"nosedown_time_s", r.nosedown_time_s},
        {"nosedown_speed_kt", r.nosedown_speed_kt},
        {"braking_distance_ft", r.braking_distance_ft},
        {"braking_time_s", r.braking_time_s}}},
      {"stall_iterations", r.stall_iterations},
      {"warnings", warnings_json(r.warnings)},
  };
  if (history.detail != HistoryDetail::none) {
    static const json names = {{"1", "touchdown alpha"},
                               {"2", "R/C available at touchdown, one engine out"},
                               {"3", "obstacle alpha"},
                               {"4", "R/C available at the obstacle, one engine out"},
                               {"5", "obstacle to touchdown"},
                               {"6", "touchdown to nosedown integration step"},
                               {"7", "conditions at nosedown"},
                               {"8", "nosedown to stop integration step"},
                               {"9", "conditions at stop"}};
    j["history"] = history_json(r.history, history, names);
  }
  return j;
}

}  // namespace milstol::api
