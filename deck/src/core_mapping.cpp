#include "core_mapping.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

#include "milstol/input_fields.hpp"

namespace milstol::deck {
namespace {

// Every listed field of `out` whose 1973 listing name the group holds, from
// the deck (milstol/input_fields.hpp: the same lists the JSON reads); a
// variable the deck never set keeps its value.
template <class Struct>
void read_listed(const VariableStore& s, const GroupSpec& g, Struct& out,
                 std::span<const input::NumberField<Struct>> fields) {
  for (const input::NumberField<Struct>& f : fields) {
    if (!*f.listing) continue;
    input::assign(out, f.member, s.real(g, f.listing, input::value_of(out, f.member).value_or(0.0)));
  }
}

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
  PropulsionData p;  // ENGNO, SCALE, THID and NENG as loaded
  read_listed(s, g, p, input::propulsion_fields());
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
  AlphaLimits l;
  read_listed(s, aero_group, l, input::alpha_limit_fields());
  return l;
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
  TakeoffRules r;  // the DATA statements
  read_listed(s, takeoff_group, r, input::takeoff_rule_fields());
  return r;
}

LandingRules landing_rules_from(const VariableStore& s) {
  LandingRules r;  // the DATA statements
  read_listed(s, landing_group, r, input::landing_rule_fields());
  return r;
}

AircraftDefinition aircraft_from(const VariableStore& s, const std::string& name) {
  const GroupSpec& g = aero_group;
  AircraftDefinition a;
  a.name = name;
  a.configuration = static_cast<Configuration>(s.integer(g, "JFIG"));
  read_listed(s, g, a, input::aircraft_fields());
  a.lift_dumpers = {s.real(g, "DCLSP"), s.real(g, "DCDSP")};
  a.engine_out_controls = {s.real(g, "EODCL"), s.real(g, "EODCD")};
  a.takeoff_limits = a.landing_limits = alpha_limits_from(s);
  a.aero_tables = aero_tables_from(s);
  a.propulsion = propulsion_from(s);
  return a;
}

}  // namespace milstol::deck
