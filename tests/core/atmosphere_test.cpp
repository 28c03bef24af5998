// ATMOS against the published 1962 US Standard Atmosphere (geopotential
// altitude) and the MIL-STD-210A day fits of the listing.
#include "milstol/atmosphere.hpp"

#include <gtest/gtest.h>

#include "milstol/errors.hpp"

using namespace milstol;

namespace {

struct StandardPoint {
  double altitude_ft;
  double temperature_R;
  double pressure_ratio;  // delta
  double density_ratio;   // sigma
};

// US Standard Atmosphere 1962 (identical to ICAO below 65,617 ft),
// geopotential altitude: temperature, pressure and density ratios.
constexpr StandardPoint standard_table[] = {
    {0.0, 518.67, 1.0000, 1.0000},        {5000.0, 500.84, 0.8321, 0.8617},
    {10000.0, 483.01, 0.6877, 0.7385},    {20000.0, 447.35, 0.4595, 0.5328},
    {30000.0, 411.69, 0.2970, 0.3741},    {40000.0, 389.97, 0.1851, 0.2462},
    {50000.0, 389.97, 0.1145, 0.1522},    {60000.0, 389.97, 0.07078, 0.09414},
    {70000.0, 392.38, 0.04380, 0.05790},
};

TEST(Atmosphere, StandardDayMatchesPublished1962Values) {
  for (const StandardPoint& p : standard_table) {
    const AirState air = atmosphere(p.altitude_ft, {DayType::standard});
    SCOPED_TRACE(p.altitude_ft);
    EXPECT_NEAR(air.temperature_R, p.temperature_R, 0.05);
    EXPECT_NEAR(air.pressure_psf / 2116.2218, p.pressure_ratio, 0.001 * p.pressure_ratio + 1e-5);
    EXPECT_NEAR(air.density_ratio, p.density_ratio, 0.001 * p.density_ratio + 1e-5);
  }
}

TEST(Atmosphere, SpeedOfSound) {
  EXPECT_NEAR(atmosphere(0.0, {}).speed_of_sound_fps, 1116.45, 0.05);
  EXPECT_NEAR(atmosphere(40000.0, {}).speed_of_sound_fps, 968.08, 0.05);
}

TEST(Atmosphere, MilStd210ASeaLevelTemperatures) {
  EXPECT_NEAR(atmosphere(0.0, {DayType::hot}).temperature_F, 103.0, 0.05);
  EXPECT_NEAR(atmosphere(0.0, {DayType::tropic}).temperature_F, 89.8, 0.05);
  EXPECT_NEAR(atmosphere(0.0, {DayType::polar}).temperature_F, -15.7, 0.05);
  EXPECT_NEAR(atmosphere(0.0, {DayType::cold}).temperature_F, -60.0, 0.05);
}

TEST(Atmosphere, MilStd210ADaysAtAltitude) {
  // The listing's fits evaluated by hand at a few altitudes (deg R).
  EXPECT_NEAR(atmosphere(2500.0, {DayType::hot}).temperature_R, 552.919, 0.001);
  EXPECT_NEAR(atmosphere(10000.0, {DayType::hot}).temperature_R, 523.721, 0.001);
  EXPECT_NEAR(atmosphere(5000.0, {DayType::cold}).temperature_R, 444.688, 1e-9);  // isothermal layer
  EXPECT_NEAR(atmosphere(90000.0, {DayType::polar}).temperature_R, 378.27, 1e-9);
  // Pressure is the standard day's at every altitude; density follows.
  const AirState hot = atmosphere(2500.0, {DayType::hot});
  const AirState standard = atmosphere(2500.0, {DayType::standard});
  EXPECT_DOUBLE_EQ(hot.pressure_psf, standard.pressure_psf);
  EXPECT_NEAR(hot.density_ratio / standard.density_ratio, standard.temperature_R / hot.temperature_R, 1e-12);
}

TEST(Atmosphere, DayFitsJoinAtTheirBreakPoints) {
  const struct {
    DayType day;
    double breaks[6];
  } cases[] = {
      {DayType::tropic, {53595., 69620.}},
      {DayType::polar, {3243., 9882., 30065.}},
      {DayType::hot, {39400., 50400., 66400.}},
      {DayType::cold, {3311., 10744., 30715., 42377., 50583., 61087.}},
  };
  for (const auto& c : cases) {
    for (double h : c.breaks) {
      if (h == 0.0) continue;
      const double below = atmosphere(h, {c.day}).temperature_R;
      const double above = atmosphere(h + 1.0, {c.day}).temperature_R;
      SCOPED_TRACE(h);
      EXPECT_NEAR(below, above, 0.35);  // a foot apart, across the join
    }
  }
}

TEST(Atmosphere, UserTemperature) {
  const AirState air = atmosphere(0.0, {DayType::user_temperature, 95.0});
  EXPECT_DOUBLE_EQ(air.temperature_F, 95.0);
  EXPECT_NEAR(air.density_ratio, 518.67 / (95.0 + 459.67), 1e-4);
}

TEST(Atmosphere, OutOfRangeAltitudeIsRefused) {
  EXPECT_THROW(check_altitude(-6000.0, {}, "h"), InvalidInput);
  EXPECT_THROW(check_altitude(100001.0, {}, "h"), InvalidInput);
  EXPECT_THROW(check_altitude(80000.0, {DayType::cold}, "h"), InvalidInput);
  EXPECT_NO_THROW(check_altitude(80000.0, {DayType::hot}, "h"));
  try {
    check_altitude(1e9, {}, "runway_altitude_ft");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "runway_altitude_ft");
  }
}

}  // namespace
