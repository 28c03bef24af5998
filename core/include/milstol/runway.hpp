#pragma once
// The runway and its environment as a planner reports them: declared
// distances, slope, surface, wind, field elevation with the altimeter
// setting, and the temperature in either unit. Every input is optional; an
// absent one leaves the 1973 behaviour (a level runway of unlimited length,
// the rules' friction pair, the headwind number, the pressure altitude and
// day given directly). docs/method.md, "Runway and environment", gives the
// sources and the decisions.
#include <optional>

namespace milstol {

// Declared distances along the runway in the direction of the takeoff, in
// the terms of 14 CFR 1.1 and ICAO Annex 14: takeoff run available (TORA),
// clearway and stopway beyond its end, and landing distance available (LDA).
// TODA = TORA + clearway, ASDA = TORA + stopway. A clearway or a stopway
// needs a TORA; a clearway may be at most half the TORA (ICAO Annex 14
// 3.5.1's recommended practice: we refuse a longer one).
struct DeclaredDistances {
  std::optional<double> takeoff_run_available_ft = std::nullopt;   // TORA
  double clearway_ft = 0.0;
  double stopway_ft = 0.0;
  std::optional<double> landing_distance_available_ft = std::nullopt;  // LDA

  std::optional<double> takeoff_distance_available_ft() const;   // TODA
  std::optional<double> accelerate_stop_distance_available_ft() const;  // ASDA
};

enum class SurfaceCondition { dry, wet };

// What sets the braking coefficient, highest precedence first:
//   braking_friction (an explicit coefficient) > rcam > rcr > condition,
// and with none of them the rules' braking_friction (the 1973 value).
// Whether the runway counts as wet for the rules (15 ft screen, 1.15 landing
// factor, reverse thrust credit) comes from `condition` when given, else
// from the code or reading (RCAM below 6 or RCR below 23 is not dry), else
// dry.
struct Surface {
  std::optional<SurfaceCondition> condition = std::nullopt;
  std::optional<int> rcr = std::nullopt;    // USAF runway condition reading, 1..26 (23 is dry)
  std::optional<int> rcam = std::nullopt;   // FAA runway condition code, 1..6 (0, nil braking, is refused)
  std::optional<double> braking_friction = std::nullopt;  // explicit airplane braking coefficient
};

struct Runway {
  std::optional<double> heading_deg = std::nullopt;  // needed with a wind; same reference as the wind's
  double slope_percent = 0.0;  // along the direction of motion, uphill positive, within +-5
  DeclaredDistances distances;
  std::optional<Surface> surface = std::nullopt;
};

// A reported wind: the direction it blows from, its steady speed and peak
// gust, in true knots (not the 1973 headwind's equivalent knots).
struct Wind {
  double from_deg = 0.0;  // 0..360
  double speed_kt = 0.0;
  std::optional<double> gust_kt = std::nullopt;  // >= speed_kt
};

struct WindComponents {
  double headwind_kt = 0;        // along the runway, tailwind negative
  double crosswind_kt = 0;       // across it, positive from the right
  double gust_headwind_kt = 0;   // the same for the gust (= steady without one)
  double gust_crosswind_kt = 0;
};

// Components of `wind` on a runway of heading `runway_heading_deg`.
WindComponents wind_components(const Wind& wind, double runway_heading_deg);

enum class PressureUnit { inHg, hPa };

// The field elevation and the altimeter setting (QNH) reported for it: the
// alternative to giving the runway's pressure altitude.
struct FieldPressure {
  double elevation_ft = 0.0;
  double altimeter_setting = 29.92;
  PressureUnit unit = PressureUnit::inHg;
};

// Pressure altitude of the field: the standard atmosphere's height of the
// pressure at which an altimeter set to QNH reads the field elevation.
double pressure_altitude_ft(const FieldPressure& field);

enum class TemperatureUnit { F, C };

struct Temperature {
  double value = 59.0;
  TemperatureUnit unit = TemperatureUnit::F;
};

double fahrenheit(const Temperature& t);

// Throw InvalidInput naming the field relative to the object ("slope_percent",
// "distances/clearway_ft", "from_deg") and the rule.
void validate(const Runway& runway);
void validate(const Wind& wind);
void validate(const FieldPressure& field);
void validate(const Temperature& temperature);

}  // namespace milstol
