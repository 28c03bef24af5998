#include "conditions_text.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "milstol/api/json_text.hpp"
#include "milstol/api/text.hpp"
#include "milstol/input_fields.hpp"
#include "runway_wire.hpp"

namespace milstol::api {
namespace {

// The members of one object gathered as the field lists give them (what
// write_fields() and write_choice() put in a json object), written in key
// order as dump_text() writes that object.
class FieldMembers {
 public:
  FieldMembers() { members_.reserve(8); }  // a case's conditions have 4 to 8

  template <class Struct>
  void add_numbers(const Struct& s, std::span<const input::NumberField<Struct>> fields) {
    for (const input::NumberField<Struct>& f : fields)
      if (input::echoed(s, f)) members_.push_back({f.name, *input::value_of(s, f.member)});
  }
  template <class Struct, class Enum>
  void add_choice(const Struct& s, const input::ChoiceField<Struct, Enum>& f) {
    if (input::echoed(s, f)) members_.push_back({f.name, Name{input::choice_name(f.choices, *input::value_of(s, f.member))}});
  }
  // "key": JSON text (it must live until finish()).
  void add_text(std::string_view key, std::string_view json_text) { members_.push_back({key, Text{json_text}}); }

  std::string finish() {
    std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) { return a.key < b.key; });
    JsonText out(160);
    out.begin_object();
    for (const Member& m : members_) {
      out.key(m.key);
      if (const double* number = std::get_if<double>(&m.value)) out.value(*number);
      else if (const Name* name = std::get_if<Name>(&m.value)) out.value(name->text);
      else out.raw(std::get<Text>(m.value).json);
    }
    return out.end_object().finish();
  }

 private:
  struct Name {
    std::string_view text;
  };
  struct Text {
    std::string_view json;
  };
  struct Member {
    std::string_view key;
    std::variant<double, Name, Text> value;
  };
  std::vector<Member> members_;
};

}  // namespace

std::string atmosphere_text(const AtmosphereSpec& a) {
  FieldMembers m;
  m.add_choice(a, input::day_field());
  if (a.day == DayType::user_temperature) m.add_numbers(a, input::atmosphere_fields());
  return m.finish();
}

std::string conditions_text(const Conditions& c) {
  // The runway, the wind, the field and the temperature, when given, as the
  // json they are written as (most cases have none).
  nlohmann::json environment = nlohmann::json::object();
  write_environment(environment, c);
  std::vector<std::string> environment_texts;
  environment_texts.reserve(environment.size());
  const std::string atmosphere = atmosphere_text(c.atmosphere);
  FieldMembers m;
  m.add_text("atmosphere", atmosphere);
  m.add_numbers(c, input::condition_fields());
  for (const auto& [key, value] : environment.items()) m.add_text(key, environment_texts.emplace_back(dump_text(value)));
  return m.finish();
}

}  // namespace milstol::api
