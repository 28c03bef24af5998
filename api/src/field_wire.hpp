#pragma once
// The field lists (milstol/input_fields.hpp) on the JSON wire: each listed
// number read (its default when absent, "is required" when it must be given)
// and written back, each choice read by its name.
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "json_reader.hpp"
#include "milstol/input_fields.hpp"

namespace milstol::api {

// A whole number is checked before it is stored: an integer member would
// truncate 2.5 to 2.
template <class Struct>
void read_field(ObjectReader& r, Struct& s, const input::NumberField<Struct>& f) {
  const bool required = f.presence == input::Presence::required;
  if (!required && !r.has(f.name)) return;
  const double v = required ? r.required_number(f.name) : r.number(f.name, 0.0);
  if (f.range.whole && v != std::floor(v)) throw invalid_field(r.pointer_of(f.name), input::rule_text(f.range));
  input::assign(s, f.member, v);
}

template <class Struct>
void read_fields(ObjectReader& r, Struct& s, std::span<const input::NumberField<Struct>> fields) {
  for (const input::NumberField<Struct>& f : fields) read_field(r, s, f);
}

template <class Struct>
void write_fields(nlohmann::json& j, const Struct& s, std::span<const input::NumberField<Struct>> fields) {
  for (const input::NumberField<Struct>& f : fields)
    if (input::echoed(s, f)) j[f.name] = *input::value_of(s, f.member);
}

// The choice named by `text`, or a 422 naming the field and the choices.
template <class Enum>
Enum choice_named(const std::string& text, std::span<const input::Choice<Enum>> choices, const std::string& pointer) {
  std::string allowed;
  for (const input::Choice<Enum>& c : choices) {
    if (text == c.name) return c.value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(c.name);
  }
  throw invalid_field(pointer, "must be one of " + allowed);
}

// Reads the choice field (its current value when absent).
template <class Struct, class Enum>
void read_choice(ObjectReader& r, Struct& s, const input::ChoiceField<Struct, Enum>& f) {
  if (r.has(f.name)) input::assign(s, f.member, choice_named(r.string(f.name, "", 60), f.choices, r.pointer_of(f.name)));
}

template <class Struct, class Enum>
void write_choice(nlohmann::json& j, const Struct& s, const input::ChoiceField<Struct, Enum>& f) {
  if (input::echoed(s, f)) j[f.name] = input::choice_name(f.choices, *input::value_of(s, f.member));
}

// The fields taken only with one choice of `choice` (their only_with): read
// when `s` has that choice, refused naming it when `s` has another.
template <class Struct, class Enum>
void read_fields_only_with(ObjectReader& r, Struct& s, const input::ChoiceField<Struct, Enum>& choice, Enum with,
                           std::span<const input::NumberField<Struct>> fields) {
  if (input::value_of(s, choice.member) == with) {
    read_fields(r, s, fields);
    return;
  }
  for (const input::NumberField<Struct>& f : fields)
    if (r.has(f.name))
      throw invalid_field(r.pointer_of(f.name), std::string("is only for \"") + choice.name + "\": \"" +
                                                    input::choice_name(choice.choices, with) + "\"");
}

// The object under `key` when given (not null), read by `fill` and closed.
template <class Sub, class Fill>
std::optional<Sub> read_object(ObjectReader& parent, const char* key, Fill&& fill) {
  if (!parent.has(key)) return std::nullopt;
  ObjectReader r(parent.raw(key), parent.pointer_of(key));
  Sub sub;
  fill(r, sub);
  r.finish();
  return sub;
}

template <class Struct>
nlohmann::json fields_json(const Struct& s, std::span<const input::NumberField<Struct>> fields) {
  nlohmann::json j = nlohmann::json::object();
  write_fields(j, s, fields);
  return j;
}

}  // namespace milstol::api
