#include "milstol/api/field_schema.hpp"

#include "milstol/input_fields.hpp"

namespace milstol::api {
namespace {

using nlohmann::json;

json described(const char* name, const char* label, const char* unit, const char* listing, bool required) {
  return json{{"name", name}, {"label", label}, {"unit", unit}, {"listing", listing}, {"required", required}};
}

// JSON Schema's keywords for a range.
void add_range(json& j, const input::Range& r) {
  if (r.lower == input::Bound::inclusive) j["minimum"] = r.min;
  if (r.lower == input::Bound::exclusive) j["exclusiveMinimum"] = r.min;
  if (r.upper == input::Bound::inclusive) j["maximum"] = r.max;
  if (r.upper == input::Bound::exclusive) j["exclusiveMaximum"] = r.max;
  if (r.whole) j["multipleOf"] = 1;
}

template <class Struct>
void add_numbers(json& out, std::span<const input::NumberField<Struct>> fields) {
  const Struct defaults{};
  for (const input::NumberField<Struct>& f : fields) {
    const bool required = f.presence == input::Presence::required;
    json j = described(f.name, f.label, f.unit, f.listing, required);
    j["type"] = "number";
    // An optional member has no default: absent is the 1973 behaviour.
    if (const auto d = input::value_of(defaults, f.member); d && !required) j["default"] = *d;
    add_range(j, f.range);
    // A range that depends on the unit chosen beside the value.
    for (const input::UnitRange& u : f.unit_ranges) add_range(j["range_by_unit"][u.unit], u.range);
    if (*f.only_with) {
      const std::string when = f.only_with;
      const auto eq = when.find('=');
      j["only_with"] = {{when.substr(0, eq), when.substr(eq + 1)}};
    }
    out.push_back(std::move(j));
  }
}

template <class Struct, class Enum>
void add_choice(json& out, const input::ChoiceField<Struct, Enum>& f, bool required) {
  json j = described(f.name, f.label, "", f.listing, required);
  j["type"] = "string";
  json names = json::array();
  for (const input::Choice<Enum>& c : f.choices) names.push_back(c.name);
  j["enum"] = std::move(names);
  if (const auto d = input::value_of(Struct{}, f.member); d && !required) j["default"] = input::choice_name(f.choices, *d);
  out.push_back(std::move(j));
}

}  // namespace

json field_schema() {
  json s = json::object();
  add_numbers(s["conditions"], input::condition_fields());
  add_choice(s["atmosphere"], input::day_field(), false);
  add_numbers(s["atmosphere"], input::atmosphere_fields());
  add_numbers(s["takeoff_rules"], input::takeoff_rule_fields());
  add_numbers(s["landing_rules"], input::landing_rule_fields());
  add_choice(s["accuracy"], input::accuracy_mode_field(), false);
  add_numbers(s["accuracy"], input::accuracy_fields());
  add_choice(s["aircraft"], input::configuration_field(), true);
  add_numbers(s["aircraft"], input::aircraft_fields());
  add_numbers(s["alpha_limits"], input::alpha_limit_fields());
  add_numbers(s["coefficient_increment"], input::increment_fields());
  add_numbers(s["propulsion"], input::propulsion_fields());
  add_choice(s["propulsion"], input::reverse_mode_field(), false);
  add_numbers(s["surface_friction"], input::surface_friction_fields());
  add_choice(s["surface_friction"], input::antiskid_field(), false);
  add_numbers(s["brakes_and_tires"], input::brakes_and_tires_fields());
  // Beyond the 1973 program.
  add_choice(s["takeoff_rules"], input::takeoff_standard_field(), false);
  add_choice(s["landing_rules"], input::landing_standard_field(), false);
  add_numbers(s["wind_factors"], input::wind_factor_fields());
  add_choice(s["v1"], input::v1_choice_field(), false);
  add_numbers(s["v1"], input::v1_fields());
  add_choice(s["rotation_speed"], input::rotation_reference_field(), false);
  add_numbers(s["rotation_speed"], input::rotation_speed_fields());
  add_numbers(s["flare"], input::flare_fields());
  add_numbers(s["runway"], input::runway_fields());
  add_numbers(s["declared_distances"], input::declared_distance_fields());
  add_choice(s["surface"], input::surface_condition_field(), false);
  add_numbers(s["surface"], input::surface_fields());
  add_numbers(s["wind"], input::wind_fields());
  add_choice(s["field"], input::pressure_unit_field(), false);
  add_numbers(s["field"], input::field_pressure_fields());
  add_choice(s["temperature"], input::temperature_unit_field(), false);
  add_numbers(s["temperature"], input::temperature_fields());
  return s;
}

}  // namespace milstol::api
