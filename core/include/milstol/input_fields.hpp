#pragma once
// Every input a client sets, listed once per input struct: its wire name, the
// member it sets, its unit, the 1973 listing's name, the rule (range) it
// must keep, and a label. A field's default is the struct's own initializer
// (the listing's DATA statements): the lists read it from a default-made
// struct, never repeat it.
//
// What reads the lists: the structs' validate() (the rule and its message),
// the JSON wire (parse and echo), the deck reader (the listing names), the
// field schema the server serves to the page, and the test that holds
// openapi.yaml against them. Adding an optional input is one line here (with
// its member in the struct): docs/architecture.md.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "milstol/aircraft.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/conditions.hpp"
#include "milstol/solver.hpp"

namespace milstol::input {

enum class Bound : unsigned char { none, inclusive, exclusive };

struct Range {
  Bound lower = Bound::none;
  double min = 0;
  Bound upper = Bound::none;
  double max = 0;
  bool whole = false;  // a whole number
};

// The ranges the lists use, by how they read.
constexpr Range any() { return {}; }
constexpr Range from_to(double lo, double hi) { return {Bound::inclusive, lo, Bound::inclusive, hi}; }
constexpr Range above(double lo) { return {Bound::exclusive, lo, Bound::none, 0}; }
constexpr Range at_least(double lo) { return {Bound::inclusive, lo, Bound::none, 0}; }
constexpr Range above_up_to(double lo, double hi) { return {Bound::exclusive, lo, Bound::inclusive, hi}; }
constexpr Range from_below(double lo, double hi) { return {Bound::inclusive, lo, Bound::exclusive, hi}; }
constexpr Range whole_from_to(double lo, double hi) { return {Bound::inclusive, lo, Bound::inclusive, hi, true}; }

enum class Presence : unsigned char { optional, required };

// The range of a value whose unit the request chooses (an altimeter setting in
// inHg or hPa): the unit's name on the wire and the range in that unit.
struct UnitRange {
  const char* unit;
  Range range;
};

// Whether the echo of an object writes the field always (the 1973 inputs:
// every default shown) or only when it is not at its default (the inputs
// beyond the 1973 program, so that a 1973 request's echo stays what it
// was). An optional member is written when it is set, either way.
enum class Echo : unsigned char { always, when_set };

// A number member, plain or optional (absent: the 1973 behaviour), or an
// optional whole number.
template <class Struct>
using NumberMember = std::variant<double Struct::*, std::optional<double> Struct::*, std::optional<int> Struct::*>;

template <class Struct>
struct NumberField {
  const char* name;     // on the wire: "flap_deg"
  NumberMember<Struct> member;
  const char* unit;     // "deg", "kt", "lb", "ft", "s", "deg/s", "ft/s", "g"; "" for a ratio
  const char* listing;  // the 1973 listing's name ("DFLP"); "" where it has none
  Range range;
  Presence presence;
  const char* label;    // a short label for a form
  const char* only_with = "";  // "day=temperature": taken only with that choice
  Echo echo = Echo::always;
  std::span<const UnitRange> unit_ranges = {};  // the range by the unit chosen beside it (`range` is then any())
};

template <class Enum>
struct Choice {
  Enum value;
  const char* name;  // on the wire
};

template <class Struct, class Enum>
using ChoiceMember = std::variant<Enum Struct::*, std::optional<Enum> Struct::*>;

template <class Struct, class Enum>
struct ChoiceField {
  const char* name;
  ChoiceMember<Struct, Enum> member;
  const char* listing;
  std::span<const Choice<Enum>> choices;
  const char* label;
  Echo echo = Echo::always;
};

// ---- reading and setting a member through its field ----------------------------

// The value, or nothing for an optional member that is not set.
template <class Struct>
std::optional<double> value_of(const Struct& s, const NumberMember<Struct>& m) {
  return std::visit(
      [&](auto member) -> std::optional<double> {
        const auto& v = s.*member;
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) return v;
        else if (v) return static_cast<double>(*v);
        else return std::nullopt;
      },
      m);
}

template <class Struct>
void assign(Struct& s, const NumberMember<Struct>& m, double v) {
  std::visit(
      [&](auto member) {
        auto& target = s.*member;
        if constexpr (std::is_same_v<std::decay_t<decltype(target)>, std::optional<int>>) target = static_cast<int>(v);
        else target = v;
      },
      m);
}

template <class Struct>
bool is_optional(const NumberMember<Struct>& m) {
  return !std::holds_alternative<double Struct::*>(m);
}

template <class Struct, class Enum>
std::optional<Enum> value_of(const Struct& s, const ChoiceMember<Struct, Enum>& m) {
  return std::visit([&](auto member) -> std::optional<Enum> { return s.*member; }, m);
}

template <class Struct, class Enum>
void assign(Struct& s, const ChoiceMember<Struct, Enum>& m, Enum v) {
  std::visit([&](auto member) { s.*member = v; }, m);
}

// Whether the echo writes the field of `s`: set, and for `when_set` not at
// the default-made struct's value.
template <class Struct, class Field>
bool echoed(const Struct& s, const Field& f) {
  const auto v = value_of(s, f.member);
  if (!v) return false;
  return f.echo == Echo::always || v != value_of(Struct{}, f.member);
}

// ---- the lists ---------------------------------------------------------------

std::span<const NumberField<Conditions>> condition_fields();
std::span<const NumberField<TakeoffRules>> takeoff_rule_fields();
std::span<const NumberField<LandingRules>> landing_rule_fields();
// temperature_F: only with the day "temperature", and then required.
std::span<const NumberField<AtmosphereSpec>> atmosphere_fields();
const ChoiceField<AtmosphereSpec, DayType>& day_field();
// tolerance: only with the mode "converged".
std::span<const NumberField<AccuracyOptions>> accuracy_fields();
const ChoiceField<AccuracyOptions, Accuracy>& accuracy_mode_field();
// The aircraft's scalars (the tables are arrays, checked on their own).
std::span<const NumberField<AircraftDefinition>> aircraft_fields();
const ChoiceField<AircraftDefinition, Configuration>& configuration_field();
std::span<const NumberField<AlphaLimits>> alpha_limit_fields();
std::span<const NumberField<CoefficientIncrement>> increment_fields();
std::span<const NumberField<PropulsionData>> propulsion_fields();
const ChoiceField<PropulsionData, ReverseMode>& reverse_mode_field();
std::span<const NumberField<SurfaceFrictionData>> surface_friction_fields();
const ChoiceField<SurfaceFrictionData, AntiskidSystem>& antiskid_field();
std::span<const NumberField<BrakesAndTires>> brakes_and_tires_fields();

// Beyond the 1973 program: the rule set and its choices, the runway and its
// environment (docs/method.md, "Rule sets", "Runway and environment").
const ChoiceField<TakeoffRules, RuleSet>& takeoff_standard_field();
const ChoiceField<LandingRules, RuleSet>& landing_standard_field();
std::span<const NumberField<WindFactors>> wind_factor_fields();
const ChoiceField<V1Selection, V1Choice>& v1_choice_field();
std::span<const NumberField<V1Selection>> v1_fields();  // speed_kt: only with the choice "given"
const ChoiceField<RotationSpeed, RotationReference>& rotation_reference_field();
std::span<const NumberField<RotationSpeed>> rotation_speed_fields();
std::span<const NumberField<Flare>> flare_fields();
std::span<const NumberField<Runway>> runway_fields();
std::span<const NumberField<DeclaredDistances>> declared_distance_fields();
const ChoiceField<Surface, SurfaceCondition>& surface_condition_field();
std::span<const NumberField<Surface>> surface_fields();
std::span<const NumberField<Wind>> wind_fields();
const ChoiceField<FieldPressure, PressureUnit>& pressure_unit_field();
std::span<const NumberField<FieldPressure>> field_pressure_fields();
const ChoiceField<Temperature, TemperatureUnit>& temperature_unit_field();
std::span<const NumberField<Temperature>> temperature_fields();

// ---- what the lists are used for -----------------------------------------------

// "must be > 0", "must be between -90 and 90", "must be > 0 and at most 400",
// "must be a whole number from 2 to 16".
std::string rule_text(const Range& range);
// Whether `value` keeps the range (a NaN or an infinity never does).
bool keeps(const Range& range, double value);

// Throws InvalidInput(prefix + name, rule) for the first field of `s` that
// breaks its range.
template <class Struct>
void check_fields(const Struct& s, std::span<const NumberField<Struct>> fields, const std::string& prefix = {});

// The range of `field` when its value is given in `unit` (its `range` when
// the range does not depend on a unit).
template <class Struct>
const Range& range_in(const NumberField<Struct>& field, const char* unit) {
  for (const UnitRange& u : field.unit_ranges)
    if (std::string_view(u.unit) == unit) return u.range;
  return field.range;
}

template <class Enum>
const char* choice_name(std::span<const Choice<Enum>> choices, Enum value) {
  for (const Choice<Enum>& c : choices)
    if (c.value == value) return c.name;
  return "";
}

}  // namespace milstol::input
