#include "milstol/runway.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "milstol/errors.hpp"
#include "milstol/input_fields.hpp"

namespace milstol {
namespace {

// The 1962 US Standard Atmosphere's troposphere, as an altimeter is built
// on it: T0 / L in feet (288.15 K / 0.0019812 K/ft) and R L / g0.
constexpr double troposphere_scale_ft = 145442.156;
constexpr double pressure_exponent = 0.190263;
constexpr double standard_pressure_hPa = 1013.25;
constexpr double hPa_per_inHg = 33.8638866667;

// The ranges are the field lists' (milstol/input_fields.hpp); the rules
// between fields are checked here after them.
void validate(const DeclaredDistances& d) {
  input::check_fields(d, input::declared_distance_fields(), "distances/");
  if ((d.clearway_ft > 0.0 || d.stopway_ft > 0.0) && !d.takeoff_run_available_ft)
    throw InvalidInput(d.clearway_ft > 0.0 ? "distances/clearway_ft" : "distances/stopway_ft",
                       "needs takeoff_run_available_ft (a clearway or stopway lies beyond the runway's end)");
  if (d.takeoff_run_available_ft && d.clearway_ft > 0.5 * *d.takeoff_run_available_ft)
    throw InvalidInput("distances/clearway_ft",
                       "must be <= half the takeoff run available (ICAO Annex 14, 3.5.1)");
}

void validate(const Surface& s) {
  if (s.rcam && *s.rcam == 0)
    throw InvalidInput("surface/rcam", "0 is nil braking action: no takeoff or landing is permitted");
  input::check_fields(s, input::surface_fields(), "surface/");
}

}  // namespace

std::optional<double> DeclaredDistances::takeoff_distance_available_ft() const {
  if (!takeoff_run_available_ft) return std::nullopt;
  return *takeoff_run_available_ft + clearway_ft;
}

std::optional<double> DeclaredDistances::accelerate_stop_distance_available_ft() const {
  if (!takeoff_run_available_ft) return std::nullopt;
  return *takeoff_run_available_ft + stopway_ft;
}

WindComponents wind_components(const Wind& wind, double runway_heading_deg) {
  // The angle between where the wind comes from and where the runway points,
  // reduced to (-180, 180]; a right angle gives an exact zero headwind.
  double angle_deg = std::remainder(wind.from_deg - runway_heading_deg, 360.0);
  auto components = [&](double speed_kt, double& along, double& across) {
    if (std::abs(angle_deg) == 90.0) {
      along = 0.0;
      across = angle_deg > 0 ? speed_kt : -speed_kt;
      return;
    }
    const double a = angle_deg * std::numbers::pi / 180.0;  // exact, not the listing's RTOD
    along = speed_kt * std::cos(a);
    across = speed_kt * std::sin(a);
  };
  WindComponents out;
  components(wind.speed_kt, out.headwind_kt, out.crosswind_kt);
  components(wind.gust_kt.value_or(wind.speed_kt), out.gust_headwind_kt, out.gust_crosswind_kt);
  return out;
}

double pressure_altitude_ft(const FieldPressure& field) {
  const double qnh_hPa = field.unit == PressureUnit::hPa ? field.altimeter_setting
                                                          : field.altimeter_setting * hPa_per_inHg;
  // The altimeter reads h = H (1 - (p / QNH)^n); the pressure altitude is
  // H (1 - (p / p0)^n). Eliminating the field pressure p:
  //   Hp = h (QNH/p0)^n + H (1 - (QNH/p0)^n).
  const double ratio = std::pow(qnh_hPa / standard_pressure_hPa, pressure_exponent);
  return field.elevation_ft * ratio + troposphere_scale_ft * (1.0 - ratio);
}

double fahrenheit(const Temperature& t) {
  return t.unit == TemperatureUnit::F ? t.value : t.value * 1.8 + 32.0;
}

void validate(const Runway& r) {
  input::check_fields(r, input::runway_fields());
  validate(r.distances);
  if (r.surface) validate(*r.surface);
}

void validate(const Wind& w) {
  input::check_fields(w, input::wind_fields());
  if (w.gust_kt && *w.gust_kt < w.speed_kt)
    throw InvalidInput("gust_kt", "must be >= speed_kt (the gust is the peak speed)");
}

// The altimeter setting's and the temperature's ranges are their units'
// (input_fields.cpp).
namespace {
template <class Struct, class Unit>
void check_in_unit(double value, std::span<const input::NumberField<Struct>> fields, std::string_view name,
                   std::span<const input::Choice<Unit>> units, Unit unit) {
  for (const input::NumberField<Struct>& field : fields) {
    if (field.name != name) continue;
    const input::Range& range = input::range_in(field, input::choice_name(units, unit));
    if (!std::isfinite(value)) throw InvalidInput(field.name, "must be a finite number");
    if (!input::keeps(range, value)) throw InvalidInput(field.name, input::rule_text(range));
  }
}
}  // namespace

void validate(const FieldPressure& f) {
  input::check_fields(f, input::field_pressure_fields());
  check_in_unit(f.altimeter_setting, input::field_pressure_fields(), "altimeter_setting",
                input::pressure_unit_field().choices, f.unit);
}

void validate(const Temperature& t) {
  check_in_unit(t.value, input::temperature_fields(), "value", input::temperature_unit_field().choices, t.unit);
}

}  // namespace milstol
