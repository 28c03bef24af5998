// The runway and environment inputs: wind components, pressure altitude
// from the altimeter setting, temperature units, the wind factors, and the
// refusal of every bad value with its field and rule.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "milstol/atmosphere.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/runway.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

Runway runway_heading(double heading_deg) {
  Runway r;
  r.heading_deg = heading_deg;
  return r;
}

TEST(WindComponents, ACrosswindAtRightAnglesHasNoHeadwind) {
  const WindComponents w = wind_components({90.0, 20.0}, 360.0);
  EXPECT_EQ(w.headwind_kt, 0.0);
  EXPECT_EQ(w.crosswind_kt, 20.0);  // from the right
  const WindComponents left = wind_components({270.0, 20.0}, 360.0);
  EXPECT_EQ(left.headwind_kt, 0.0);
  EXPECT_EQ(left.crosswind_kt, -20.0);
}

TEST(WindComponents, HeadTailAndOblique) {
  EXPECT_DOUBLE_EQ(wind_components({250.0, 15.0}, 250.0).headwind_kt, 15.0);
  EXPECT_DOUBLE_EQ(wind_components({70.0, 15.0}, 250.0).headwind_kt, -15.0);
  const WindComponents w = wind_components({40.0, 20.0, 30.0}, 10.0);  // 30 deg off the nose, from the right
  EXPECT_NEAR(w.headwind_kt, 20.0 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(w.crosswind_kt, 10.0, 1e-12);
  EXPECT_NEAR(w.gust_headwind_kt, 30.0 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(w.gust_crosswind_kt, 15.0, 1e-12);
  // Across north: from 350 on runway 010 is 20 deg off the nose, from the left.
  EXPECT_NEAR(wind_components({350.0, 10.0}, 10.0).crosswind_kt, -10.0 * std::sin(20.0 * M_PI / 180.0), 1e-12);
}

TEST(PressureAltitude, StandardSettingGivesTheElevation) {
  EXPECT_EQ(pressure_altitude_ft({2500.0, 1013.25, PressureUnit::hPa}), 2500.0);
  // 29.92 inHg is 1013.21 hPa: about a foot above.
  EXPECT_NEAR(pressure_altitude_ft({2500.0, 29.92, PressureUnit::inHg}), 2501.1, 0.2);
}

TEST(PressureAltitude, AgreesWithTheAtmosphereAtTheFieldPressure) {
  // The altimeter relation gives the field pressure from QNH; the 1962
  // standard atmosphere at the pressure altitude must have that pressure.
  for (double elevation_ft : {0.0, 3000.0, 8000.0}) {
    for (double qnh_inHg : {28.9, 29.92, 30.6}) {
      const double qnh_psf = qnh_inHg * 70.726;  // 1 inHg = 70.726 psf
      const double field_psf = qnh_psf * std::pow(1.0 - elevation_ft / 145442.156, 1.0 / 0.190263);
      const double hp = pressure_altitude_ft({elevation_ft, qnh_inHg, PressureUnit::inHg});
      EXPECT_NEAR(atmosphere(hp, {}).pressure_psf / field_psf, 1.0, 2e-4) << elevation_ft << " " << qnh_inHg;
    }
  }
  // One inch of mercury low at sea level: about 940 ft (the NWS formula,
  // 145366.45 (1 - (979.34 / 1013.25)^0.190284), gives 938.7 ft).
  EXPECT_NEAR(pressure_altitude_ft({0.0, 28.92, PressureUnit::inHg}), 938.7, 1.0);
}

TEST(Temperature, CelsiusAndFahrenheit) {
  EXPECT_DOUBLE_EQ(fahrenheit({15.0, TemperatureUnit::C}), 59.0);
  EXPECT_DOUBLE_EQ(fahrenheit({-40.0, TemperatureUnit::C}), -40.0);
  EXPECT_DOUBLE_EQ(fahrenheit({100.0, TemperatureUnit::F}), 100.0);
}

class RunwayInputs : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions sample = reference::sample_conditions();
  TakeoffRules takeoff_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();
};

TEST_F(RunwayInputs, FieldPressureAndCelsiusSolveAsTheirPressureAltitudeAndUserDay) {
  Conditions given = sample;
  given.runway_altitude_ft = 0;
  given.atmosphere = {};
  given.field = FieldPressure{2300.0, 30.12, PressureUnit::inHg};
  given.temperature = Temperature{35.0, TemperatureUnit::C};
  Conditions direct = sample;
  direct.runway_altitude_ft = pressure_altitude_ft(*given.field);
  direct.atmosphere = {DayType::user_temperature, 95.0};
  const TakeoffResult a = solve_takeoff(*aircraft, given, takeoff_rules);
  const TakeoffResult b = solve_takeoff(*aircraft, direct, takeoff_rules);
  EXPECT_EQ(a.balanced_field_length_ft, b.balanced_field_length_ft);
  EXPECT_EQ(a.v1_kt, b.v1_kt);
  ASSERT_TRUE(a.runway);
  EXPECT_EQ(a.runway->pressure_altitude_ft, direct.runway_altitude_ft);
  EXPECT_NEAR(a.runway->temperature_F, 95.0, 1e-9);
  EXPECT_FALSE(b.runway);  // no runway input: the 1973 result
}

TEST_F(RunwayInputs, AReportedWindIsTrueKnotsWhereTheHeadwindIsEquivalent) {
  Conditions wind = sample;
  wind.runway = runway_heading(180.0);
  wind.wind = Wind{180.0, 20.0};
  Conditions equivalent = sample;
  const double sigma = atmosphere(sample.runway_altitude_ft, sample.atmosphere).density_ratio;
  equivalent.headwind_kt = 20.0 * std::sqrt(sigma);
  const TakeoffResult a = solve_takeoff(*aircraft, wind, takeoff_rules);
  const TakeoffResult b = solve_takeoff(*aircraft, equivalent, takeoff_rules);
  EXPECT_NEAR(a.balanced_field_length_ft, b.balanced_field_length_ft, 1e-6);
  ASSERT_TRUE(a.runway && a.runway->wind);
  EXPECT_EQ(a.runway->headwind_used_kt, 20.0);
  EXPECT_TRUE(a.runway->headwind_is_true);
}

TEST_F(RunwayInputs, AWindAtRightAnglesSolvesAsCalm) {
  Conditions c = sample;
  c.runway = runway_heading(360.0);
  c.wind = Wind{90.0, 20.0};
  const TakeoffResult crosswind = solve_takeoff(*aircraft, c, takeoff_rules);
  const TakeoffResult calm = solve_takeoff(*aircraft, sample, takeoff_rules);
  EXPECT_EQ(crosswind.balanced_field_length_ft, calm.balanced_field_length_ft);
  EXPECT_EQ(crosswind.runway->wind->crosswind_kt, 20.0);
  EXPECT_EQ(crosswind.runway->headwind_used_kt, 0.0);
  EXPECT_FALSE(crosswind.runway->crosswind_within_limit);  // the sample has no limit
}

TEST_F(RunwayInputs, TheCrosswindLimitCountsTheGust) {
  AircraftDefinition d = reference::sample_aircraft();
  d.max_crosswind_kt = 25.0;
  const auto limited = Aircraft::build(d);
  Conditions c = sample;
  c.runway = runway_heading(360.0);
  c.wind = Wind{90.0, 20.0};
  const LandingResult steady = solve_landing(*limited, c, landing_rules);
  ASSERT_TRUE(steady.runway && steady.runway->crosswind_within_limit);
  EXPECT_TRUE(*steady.runway->crosswind_within_limit);
  c.wind->gust_kt = 28.0;
  const LandingResult gusting = solve_landing(*limited, c, landing_rules);
  EXPECT_FALSE(*gusting.runway->crosswind_within_limit);
  EXPECT_EQ(*gusting.runway->crosswind_limit_kt, 25.0);
}

TEST_F(RunwayInputs, WindFactorsScaleTheHeadwindAndTheTailwind) {
  Conditions c = sample;
  c.headwind_kt = 20.0;
  TakeoffRules factored = takeoff_rules;
  factored.wind_factors = WindFactors{0.5, 1.5};
  Conditions half = sample;
  half.headwind_kt = 10.0;
  EXPECT_EQ(solve_takeoff(*aircraft, c, factored).balanced_field_length_ft,
            solve_takeoff(*aircraft, half, takeoff_rules).balanced_field_length_ft);
  c.headwind_kt = -4.0;
  Conditions tail = sample;
  tail.headwind_kt = -6.0;
  EXPECT_NEAR(solve_takeoff(*aircraft, c, factored).balanced_field_length_ft,
              solve_takeoff(*aircraft, tail, takeoff_rules).balanced_field_length_ft, 1e-9);
}

// Each bad value is refused with the field named as the wire names it.
void expect_refused(const std::function<void()>& f, const std::string& field, const std::string& rule_part) {
  try {
    f();
    ADD_FAILURE() << "accepted; expected " << field;
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), field);
    EXPECT_NE(e.rule().find(rule_part), std::string::npos) << e.rule();
  }
}

TEST_F(RunwayInputs, BadValuesAreRefusedWithTheirFieldAndRule) {
  auto with = [&](auto change) {
    Conditions c = sample;
    c.runway = runway_heading(90.0);
    change(c);
    return [c] { validate(c); };
  };
  expect_refused(with([](Conditions& c) { c.runway->slope_percent = 5.1; }), "runway/slope_percent", "between -5 and 5");
  expect_refused(with([](Conditions& c) { c.runway->slope_percent = -6; }), "runway/slope_percent", "between -5 and 5");
  expect_refused(with([](Conditions& c) { c.wind = Wind{361.0, 10.0}; }), "wind/from_deg", "between 0 and 360");
  expect_refused(with([](Conditions& c) { c.wind = Wind{10.0, 10.0, 8.0}; }), "wind/gust_kt", ">= speed_kt");
  expect_refused(with([](Conditions& c) { c.runway->heading_deg.reset(); c.wind = Wind{10.0, 10.0}; }),
                 "runway/heading_deg", "head and cross");
  expect_refused(with([](Conditions& c) { c.headwind_kt = 5; c.wind = Wind{10.0, 10.0}; }), "headwind_kt",
                 "one or the other");
  expect_refused(with([](Conditions& c) { c.runway->surface = Surface{}; c.runway->surface->rcr = 0; }),
                 "runway/surface/rcr", "1 to 26");
  expect_refused(with([](Conditions& c) { c.runway->surface = Surface{}; c.runway->surface->rcam = 0; }),
                 "runway/surface/rcam", "nil braking");
  expect_refused(with([](Conditions& c) { c.runway->surface = Surface{}; c.runway->surface->rcam = 7; }),
                 "runway/surface/rcam", "1 to 6");
  expect_refused(with([](Conditions& c) {
                   c.runway->distances.takeoff_run_available_ft = 6000;
                   c.runway->distances.clearway_ft = 3001;
                 }),
                 "runway/distances/clearway_ft", "half the takeoff run available");
  expect_refused(with([](Conditions& c) { c.runway->distances.stopway_ft = 500; }), "runway/distances/stopway_ft",
                 "needs takeoff_run_available_ft");
  expect_refused(with([](Conditions& c) { c.runway->distances.landing_distance_available_ft = 0; }),
                 "runway/distances/landing_distance_available_ft", "> 0");
  expect_refused(with([](Conditions& c) { c.field = FieldPressure{1000, 29.92}; }), "runway_altitude_ft",
                 "one or the other");
  expect_refused(with([](Conditions& c) {
                   c.runway_altitude_ft = 0;
                   c.field = FieldPressure{1000, 1200, PressureUnit::hPa};
                 }),
                 "field/altimeter_setting", "between 846 and 1100");
  expect_refused(with([](Conditions& c) { c.temperature = Temperature{30, TemperatureUnit::C}; }), "atmosphere/day",
                 "one or the other");
  expect_refused(with([](Conditions& c) {
                   c.atmosphere = {};
                   c.temperature = Temperature{80, TemperatureUnit::C};
                 }),
                 "temperature/value", "between -73 and 71");
}

TEST_F(RunwayInputs, RuleChoicesOutsideTheirRuleSetAreRefused) {
  TakeoffRules t = takeoff_rules;
  t.rotation_speed = RotationSpeed{RotationReference::speed, 90.0};
  expect_refused([&] { validate(t); }, "rotation_speed", "only under far-25");
  t = takeoff_rules;
  t.v1.choice = V1Choice::lowest;
  expect_refused([&] { validate(t); }, "v1/choice", "only under far-25");
  t = takeoff_rules;
  t.standard = RuleSet::far_25;
  t.wind_factors = WindFactors{0.6, 1.5};
  expect_refused([&] { validate(t); }, "wind_factors/headwind", "FAR 25.105(d)(1)");
  t.standard = RuleSet::milstol_1973;  // the military set may be told otherwise
  EXPECT_NO_THROW(validate(t));
  LandingRules l = landing_rules;
  l.flare = Flare{};
  l.flare->pitch_rate_dps = 3.0;
  expect_refused([&] { validate(l); }, "flare", "only under far-25");
  l.standard = RuleSet::far_25;
  EXPECT_NO_THROW(validate(l));
  l.flare->load_factor_increment = 0.1;
  expect_refused([&] { validate(l); }, "flare", "one of pitch_rate_dps and load_factor_increment");
}

TEST_F(RunwayInputs, AircraftSurfaceTablesAreValidated) {
  AircraftDefinition d = reference::sample_aircraft();
  d.surface_friction = SurfaceFrictionData{};
  d.surface_friction->rcam_braking_friction = {0.05, 0.1, 0.15};
  expect_refused([&] { validate(d); }, "surface_friction/rcam_braking_friction", "");
  d.surface_friction->rcam_braking_friction.clear();
  d.surface_friction->rcr = {5, 12, 23};
  d.surface_friction->rcr_braking_friction = {0.05, 0.12};
  expect_refused([&] { validate(d); }, "surface_friction/rcr_braking_friction", "");
  d.surface_friction->rcr_braking_friction = {0.05, 0.12, 0.3};
  d.surface_friction->max_tire_pressure_psi = 350;
  expect_refused([&] { validate(d); }, "surface_friction/max_tire_pressure_psi", "between 10 and 300");
  d.surface_friction->max_tire_pressure_psi = 180;
  EXPECT_NO_THROW(validate(d));
}

}  // namespace
