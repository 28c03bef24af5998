// The wire format: round trips, defaults, strictness, canonical ids.
#include "milstol/api/wire.hpp"

#include <gtest/gtest.h>

#include "milstol/api/hashing.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/reference_case.hpp"

using namespace milstol;
using namespace milstol::api;

namespace {

std::string pointer_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Problem& p) {
    return p.pointer;
  }
  return "no problem";
}

TEST(Wire, AircraftRoundTrips) {
  const AircraftDefinition a = reference::sample_aircraft();
  EXPECT_EQ(parse_aircraft(to_json(a), "/aircraft"), a);
}

TEST(Wire, RulesRoundTripAndDefaultAsTheListing) {
  const TakeoffRules t = parse_takeoff_rules(json{{"vmcg_kt", 65}}, "/rules");
  EXPECT_EQ(t.liftoff_speed_ratio, 1.05);
  EXPECT_EQ(t.flap_deg, 25.0);
  EXPECT_EQ(t.braking_delay_s, 2.0);
  const LandingRules l = parse_landing_rules(json::object(), "/rules");
  EXPECT_EQ(l.flap_deg, 60.0);
  EXPECT_EQ(l.max_sink_rate_fps, 10.0);
  EXPECT_EQ(l.glide_slope_deg, -7.5);
  const TakeoffRules s = reference::sample_takeoff_rules();
  const TakeoffRules back = parse_takeoff_rules(to_json(s), "/rules");
  EXPECT_EQ(to_json(back), to_json(s));
}

TEST(Wire, ConditionsAndAtmosphere) {
  const Conditions c = parse_conditions(
      json{{"weight_lb", 100000}, {"atmosphere", {{"day", "temperature"}, {"temperature_F", 95}}}}, "/conditions");
  EXPECT_EQ(c.atmosphere.day, DayType::user_temperature);
  EXPECT_EQ(c.atmosphere.temperature_F, 95);
  EXPECT_EQ(c.runway_altitude_ft, 0);
  EXPECT_EQ(pointer_of([] { parse_conditions(json{{"weight_lb", 1}, {"atmosphere", {{"day", "temperature"}}}}, "/c"); }),
            "/c/atmosphere/temperature_F");
  EXPECT_EQ(pointer_of([] { parse_conditions(json{{"weight_lb", 1}, {"atmosphere", {{"day", "hot"}, {"temperature_F", 1}}}}, "/c"); }),
            "/c/atmosphere/temperature_F");
}

TEST(Wire, RefusesUnknownFieldsAndWrongTypes) {
  EXPECT_EQ(pointer_of([] { parse_takeoff_rules(json{{"vmcg_kt", 65}, {"vsc", 1.1}}, "/rules"); }), "/rules/vsc");
  EXPECT_EQ(pointer_of([] { parse_takeoff_rules(json{{"vmcg_kt", "65"}}, "/rules"); }), "/rules/vmcg_kt");
  EXPECT_EQ(pointer_of([] { parse_conditions(json::array(), "/conditions"); }), "/conditions");
  json a = to_json(reference::sample_aircraft());
  a["aero_tables"]["drag_coefficient"][3] = nullptr;
  EXPECT_EQ(pointer_of([&] { parse_aircraft(a, "/aircraft"); }), "/aircraft/aero_tables/drag_coefficient/3");
}

TEST(Wire, PointerTokensAreEscaped) {
  EXPECT_EQ(pointer_of([] { parse_takeoff_rules(json{{"vmcg_kt", 65}, {"a/b~c", 1}}, "/rules"); }),
            "/rules/a~1b~0c");
}

TEST(Hashing, IdIgnoresKeyOrderWhitespaceAndNumberSpelling) {
  const AircraftDefinition a = reference::sample_aircraft();
  const std::string text = to_json(a).dump(2);
  json reparsed = json::parse(text);
  reparsed["wing_area_ft2"] = 1550;  // an integer now
  EXPECT_EQ(aircraft_id(parse_aircraft(reparsed, "")), aircraft_id(a));
  AircraftDefinition b = a;
  b.aero_tables.lift_coefficient[0] += 1e-9;
  EXPECT_NE(aircraft_id(b), aircraft_id(a));
  EXPECT_EQ(aircraft_id(a).size(), 32u);
}

TEST(Hashing, Sha256KnownVector) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Results, HistoryIsColumnarAndThinnedOnRequest) {
  TakeoffResult r;
  for (int i = 0; i < 10; ++i) {
    HistoryRow row;
    row.segment = 10;
    row.integration_step = true;
    row.time_s = i;
    r.history.push_back(row);
  }
  HistoryRow end;
  end.segment = 11;
  r.history.push_back(end);
  EXPECT_FALSE(to_json(r, {}).contains("history"));
  EXPECT_EQ(to_json(r, {HistoryDetail::all, 0.0})["history"]["rows"].size(), 11u);
  EXPECT_EQ(to_json(r, {HistoryDetail::all, 3.0})["history"]["rows"].size(), 5u);  // t = 0, 3, 6, 9 and the end
  EXPECT_EQ(to_json(r, {HistoryDetail::conditions, 0.0})["history"]["rows"].size(), 1u);
}

}  // namespace
