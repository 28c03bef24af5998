// conditions_text: a case's conditions written straight as JSON text, byte
// for byte what dump_text(to_json(c)) writes, over every atmosphere form and
// with each part of the environment a case can carry.
#include "conditions_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"

namespace {

using milstol::AtmosphereSpec;
using milstol::Conditions;
using milstol::DayType;
using namespace milstol::api;

std::vector<AtmosphereSpec> every_atmosphere() {
  std::vector<AtmosphereSpec> all;
  for (DayType day : {DayType::standard, DayType::tropic, DayType::polar, DayType::hot, DayType::cold})
    all.push_back({day, 59.0});
  // A temperature set on another day is not echoed; on the user-temperature day it is.
  all.push_back({DayType::hot, 101.5});
  for (double t : {59.0, -100.0, 0.0, -0.0, 75.25, 160.0, 1.0 / 3.0}) all.push_back({DayType::user_temperature, t});
  return all;
}

TEST(ConditionsText, EveryAtmosphereFormAsDumpTextWritesIt) {
  for (const AtmosphereSpec& a : every_atmosphere()) {
    EXPECT_EQ(atmosphere_text(a), dump_text(to_json(a))) << dump_text(to_json(a));
  }
  EXPECT_EQ(atmosphere_text({DayType::user_temperature, 75.25}), "{\"day\":\"temperature\",\"temperature_F\":75.25}");
  EXPECT_EQ(atmosphere_text({DayType::hot, 101.5}), "{\"day\":\"hot\"}");
}

TEST(ConditionsText, NumbersAndAtmospheresAsDumpTextWritesThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> weights{135000.0, 1.0, 125000.5, 1e-7, 4.9e6, 123456.789012345, -0.0, nan};
  const std::vector<double> altitudes{0.0, 2500.0, -5000.0, 39999.99, 1.0 / 3.0, -0.0};
  const std::vector<double> headwinds{0.0, 10.0, -50.0, 99.9, 1e-300};
  size_t compared = 0;
  for (const AtmosphereSpec& a : every_atmosphere())
    for (double w : weights)
      for (double h : altitudes)
        for (double v : headwinds) {
          const Conditions c{w, h, v, a};
          ASSERT_EQ(conditions_text(c), dump_text(to_json(c)));
          ++compared;
        }
  EXPECT_EQ(compared, every_atmosphere().size() * weights.size() * altitudes.size() * headwinds.size());
  EXPECT_EQ(conditions_text({135000.0, 2500.0, 0.0, {DayType::hot, 59.0}}),
            "{\"atmosphere\":{\"day\":\"hot\"},\"headwind_kt\":0.0,\"runway_altitude_ft\":2500.0,\"weight_lb\":135000.0}");
}

TEST(ConditionsText, TheEnvironmentAtItsPlaceInKeyOrder) {
  Conditions base{135000.0, 0.0, 0.0, {DayType::user_temperature, 80.0}};
  std::vector<Conditions> cases;
  Conditions runway = base;
  runway.runway = milstol::Runway{};
  runway.runway->heading_deg = 270.0;
  runway.runway->slope_percent = 0.5;
  runway.runway->distances.takeoff_run_available_ft = 5000.0;
  runway.runway->distances.clearway_ft = 300.0;
  cases.push_back(runway);
  Conditions surface = runway;
  surface.runway->surface = milstol::Surface{milstol::SurfaceCondition::wet, 12, std::nullopt, 0.25};
  cases.push_back(surface);
  Conditions wind = surface;
  wind.wind = milstol::Wind{250.0, 12.0, 20.0};
  cases.push_back(wind);
  Conditions field = base;
  field.atmosphere = {};
  field.field = milstol::FieldPressure{1200.0, 1013.0, milstol::PressureUnit::hPa};
  field.temperature = milstol::Temperature{21.5, milstol::TemperatureUnit::C};
  cases.push_back(field);
  Conditions everything = wind;
  everything.atmosphere = {};
  everything.field = field.field;
  everything.temperature = field.temperature;
  cases.push_back(everything);
  for (const Conditions& c : cases) EXPECT_EQ(conditions_text(c), dump_text(to_json(c)));
  const std::string text = conditions_text(everything);
  // field < headwind_kt < runway < runway_altitude_ft < temperature < weight_lb < wind
  EXPECT_LT(text.find("\"field\""), text.find("\"headwind_kt\""));
  EXPECT_LT(text.find("\"runway\""), text.find("\"runway_altitude_ft\""));
  EXPECT_LT(text.find("\"temperature\""), text.find("\"weight_lb\""));
  EXPECT_LT(text.find("\"weight_lb\""), text.find("\"wind\""));
}

}  // namespace
