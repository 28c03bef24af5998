#include "milstol/api/wire.hpp"

#include <cmath>
#include <stdexcept>

#include "field_wire.hpp"
#include "history_wire.hpp"
#include "runway_wire.hpp"
#include "told_wire.hpp"
#include "json_reader.hpp"
#include "milstol/errors.hpp"
#include "milstol/input_fields.hpp"
#include "wire_number.hpp"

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

constexpr std::pair<HistoryDetail, const char*> history_names[] = {
    {HistoryDetail::none, "none"}, {HistoryDetail::conditions, "conditions"}, {HistoryDetail::all, "all"}};
constexpr std::pair<HistoryFormat, const char*> history_format_names[] = {{HistoryFormat::rows, "rows"},
                                                                          {HistoryFormat::columns, "columns"}};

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
  read_fields(r, l, input::alpha_limit_fields());
  r.finish();
  return l;
}

CoefficientIncrement parse_increment(ObjectReader& parent, const char* key) {
  ObjectReader r(parent.raw(key), parent.pointer_of(key));
  CoefficientIncrement inc;
  read_fields(r, inc, input::increment_fields());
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
  read_fields(r, p, input::propulsion_fields());
  read_choice(r, p, input::reverse_mode_field());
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

const char* to_string(Configuration c) { return input::choice_name(input::configuration_field().choices, c); }
const char* to_string(DayType d) { return input::choice_name(input::day_field().choices, d); }

AircraftDefinition parse_aircraft(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  AircraftDefinition a;
  a.name = r.string("name", "", max_name_length);
  if (!r.has("configuration")) throw invalid_field(r.pointer_of("configuration"), "is required");
  read_choice(r, a, input::configuration_field());
  read_fields(r, a, input::aircraft_fields());
  read_surface_friction(r, a);
  read_brakes_and_tires(r, a);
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
  read_choice(r, a, input::day_field());
  read_fields_only_with(r, a, input::day_field(), DayType::user_temperature, input::atmosphere_fields());
  r.finish();
  return a;
}

namespace {

// `weight_rule` empty: the weight is required; else it is refused with that rule.
Conditions read_conditions(const json& j, const std::string& pointer, const std::string& weight_rule) {
  ObjectReader r(j, pointer);
  Conditions c;
  if (!weight_rule.empty() && r.has("weight_lb")) throw invalid_field(r.pointer_of("weight_lb"), weight_rule);
  for (const input::NumberField<Conditions>& f : input::condition_fields()) {
    if (!weight_rule.empty() && f.member == input::NumberMember<Conditions>(&Conditions::weight_lb)) continue;  // the analysis finds it
    read_field(r, c, f);
  }
  if (r.has("atmosphere")) c.atmosphere = parse_atmosphere(r.raw("atmosphere"), r.pointer_of("atmosphere"));
  read_environment(r, c);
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

namespace {

// A phase's rules: its listed numbers, then its rule set's objects; checked.
template <class Rules>
Rules parse_rules(const json& j, const std::string& pointer, std::span<const input::NumberField<Rules>> fields) {
  ObjectReader r(j, pointer);
  Rules rules;
  read_fields(r, rules, fields);
  read_rule_set(r, rules);
  r.finish();
  validated(pointer, [&] { validate(rules); });
  return rules;
}

}  // namespace

TakeoffRules parse_takeoff_rules(const json& j, const std::string& pointer) {
  return parse_rules(j, pointer, input::takeoff_rule_fields());
}

LandingRules parse_landing_rules(const json& j, const std::string& pointer) {
  return parse_rules(j, pointer, input::landing_rule_fields());
}

HistoryOptions parse_history_options(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  HistoryOptions h;
  h.detail = parse_enum(r.string("history", "none", 20), history_names, r.pointer_of("history"));
  h.interval_s = r.number("history_interval_s", 0.0);
  if (h.interval_s < 0.0 || h.interval_s > 100.0)
    throw invalid_field(r.pointer_of("history_interval_s"), "must be between 0 and 100");
  h.format = parse_enum(r.string("history_format", "rows", 20), history_format_names, r.pointer_of("history_format"));
  const double digits = r.number("history_digits", h.digits);
  if (digits < 3 || digits > 17 || digits != std::floor(digits))
    throw invalid_field(r.pointer_of("history_digits"), "must be a whole number from 3 to 17");
  h.digits = static_cast<int>(digits);
  r.finish();
  return h;
}

AccuracyOptions parse_accuracy(const json& j, const std::string& pointer) {
  ObjectReader r(j, pointer);
  AccuracyOptions a;
  read_choice(r, a, input::accuracy_mode_field());
  read_fields_only_with(r, a, input::accuracy_mode_field(), Accuracy::converged, input::accuracy_fields());
  r.finish();
  validated(pointer, [&] { validate(a); });
  return a;
}

json to_json(const AccuracyOptions& a) {
  json j;
  write_choice(j, a, input::accuracy_mode_field());
  if (a.mode == Accuracy::converged) write_fields(j, a, input::accuracy_fields());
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
  s.slope_percent = step("runway_slope_percent", s.slope_percent);
  s.wind_kt = step("wind_speed_kt", s.wind_kt);
  r.finish();
  return s;
}

json to_json(const SensitivitySteps& s) {
  return {{"weight_lb", s.weight_lb},
          {"runway_altitude_ft", s.altitude_ft},
          {"temperature_F", s.temperature_F},
          {"headwind_kt", s.headwind_kt},
          {"runway_slope_percent", s.slope_percent},
          {"wind_speed_kt", s.wind_kt}};
}

json to_json(const HistoryOptions& h) {
  return {{"history", enum_name(h.detail, history_names)},
          {"history_interval_s", h.interval_s},
          {"history_format", enum_name(h.format, history_format_names)},
          {"history_digits", h.digits}};
}

json to_json(const AircraftDefinition& a) {
  const auto limits = [](const AlphaLimits& l) {
    json j;
    write_fields(j, l, input::alpha_limit_fields());
    return j;
  };
  const auto increment = [](const CoefficientIncrement& i) {
    json j;
    write_fields(j, i, input::increment_fields());
    return j;
  };
  const AeroTableData& t = a.aero_tables;
  const PropulsionData& p = a.propulsion;
  json propulsion{{"airspeed_kt", p.airspeed_kt},
                  {"max_gross_thrust_lb", p.max_gross_thrust_lb},
                  {"ram_drag_lb", p.ram_drag_lb},
                  {"idle_gross_thrust_lb", p.idle_gross_thrust_lb},
                  {"slot_thrust_lb", p.slot_thrust_lb},
                  {"reverse_thrust_lb", p.reverse_thrust_lb},
                  {"windmill_drag_lb", p.windmill_drag_lb}};
  write_fields(propulsion, p, input::propulsion_fields());
  write_choice(propulsion, p, input::reverse_mode_field());
  json j{
      {"name", a.name},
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
      {"propulsion", std::move(propulsion)},
  };
  write_choice(j, a, input::configuration_field());
  write_fields(j, a, input::aircraft_fields());
  write_surface_friction(j, a);
  write_brakes_and_tires(j, a);
  return j;
}

json to_json(const AtmosphereSpec& a) {
  json j;
  write_choice(j, a, input::day_field());
  if (a.day == DayType::user_temperature) write_fields(j, a, input::atmosphere_fields());
  return j;
}

json to_json(const Conditions& c) {
  json j{{"atmosphere", to_json(c.atmosphere)}};
  write_fields(j, c, input::condition_fields());
  write_environment(j, c);
  return j;
}

json to_json_without_weight(const Conditions& c) {
  json j = to_json(c);
  j.erase("weight_lb");
  return j;
}

json to_json(const TakeoffRules& t) {
  json j = json::object();
  write_fields(j, t, input::takeoff_rule_fields());
  write_rule_set(j, t);
  return j;
}

json to_json(const LandingRules& l) {
  json j = json::object();
  write_fields(j, l, input::landing_rule_fields());
  write_rule_set(j, l);
  return j;
}

json to_json(const Warning& w) {
  return {{"code", w.code}, {"severity", milstol::to_string(w.severity)}, {"message", w.message}};
}

}  // namespace milstol::api
