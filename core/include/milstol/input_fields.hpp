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
#include <span>
#include <string>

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

template <class Struct>
struct NumberField {
  const char* name;     // on the wire: "flap_deg"
  double Struct::*member;
  const char* unit;     // "deg", "kt", "lb", "ft", "s", "deg/s", "ft/s", "g"; "" for a ratio
  const char* listing;  // the 1973 listing's name ("DFLP"); "" where it has none
  Range range;
  Presence presence;
  const char* label;    // a short label for a form
  const char* only_with = "";  // "day=temperature": taken only with that choice
};

template <class Enum>
struct Choice {
  Enum value;
  const char* name;  // on the wire
};

template <class Struct, class Enum>
struct ChoiceField {
  const char* name;
  Enum Struct::*member;
  const char* listing;
  std::span<const Choice<Enum>> choices;
  const char* label;
};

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

template <class Enum>
const char* choice_name(std::span<const Choice<Enum>> choices, Enum value) {
  for (const Choice<Enum>& c : choices)
    if (c.value == value) return c.name;
  return "";
}

}  // namespace milstol::input
