#include "milstol/aircraft.hpp"

#include <cmath>

#include "milstol/errors.hpp"
#include "milstol/input_fields.hpp"
#include "surface_friction.hpp"
#include "validation.hpp"

namespace milstol {
namespace {

void validate_aero_tables(const AeroTableData& t) {
  check_breakpoints(t.alpha_deg, 4, "aero_tables/alpha_deg");
  check_breakpoints(t.thrust_coefficient, 4, "aero_tables/thrust_coefficient");
  check_breakpoints(t.flap_deg, 4, "aero_tables/flap_deg");
  const size_t cells = t.alpha_deg.size() * t.thrust_coefficient.size() * t.flap_deg.size();
  check_values(t.lift_coefficient, cells, "aero_tables/lift_coefficient");
  check_values(t.drag_coefficient, cells, "aero_tables/drag_coefficient");
}

void validate_optional_table(const std::vector<double>& values, size_t size, const std::string& field) {
  if (!values.empty()) check_values(values, size, field);
}

void validate_propulsion(const PropulsionData& p) {
  input::check_fields(p, input::propulsion_fields(), "propulsion/");
  check_breakpoints(p.airspeed_kt, 2, "propulsion/airspeed_kt");
  const size_t n = p.airspeed_kt.size();
  check_values(p.max_gross_thrust_lb, n, "propulsion/max_gross_thrust_lb");
  for (size_t i = 0; i < n; ++i) {
    if (!(p.max_gross_thrust_lb[i] > 0.0))
      throw InvalidInput("propulsion/max_gross_thrust_lb/" + std::to_string(i),
                         "must be > 0 (throttle settings are ratios of it)");
  }
  check_values(p.ram_drag_lb, n, "propulsion/ram_drag_lb");
  check_values(p.idle_gross_thrust_lb, n, "propulsion/idle_gross_thrust_lb");
  validate_optional_table(p.slot_thrust_lb, n, "propulsion/slot_thrust_lb");
  validate_optional_table(p.reverse_thrust_lb, n, "propulsion/reverse_thrust_lb");
  validate_optional_table(p.windmill_drag_lb, n, "propulsion/windmill_drag_lb");
}

// The ranges are the field list's; the energy limit and the brakes that share it go together.
void validate_brakes_and_tires(const BrakesAndTires& b) {
  input::check_fields(b, input::brakes_and_tires_fields(), "brakes_and_tires/");
  if (b.brake_energy_limit_ft_lb && !b.braked_wheels)
    throw InvalidInput("brakes_and_tires/braked_wheels", "is needed with brake_energy_limit_ft_lb (the brakes sharing it)");
  if (b.braked_wheels && !b.brake_energy_limit_ft_lb)
    throw InvalidInput("brakes_and_tires/brake_energy_limit_ft_lb", "is needed with braked_wheels");
}

Table1D table_or_zero(const std::vector<double>& x, const std::vector<double>& y, const char* name) {
  return Table1D(x, y.empty() ? std::vector<double>(x.size(), 0.0) : y, name);
}

}  // namespace

// The scalars' ranges are the field lists' (milstol/input_fields.hpp).
void validate(const AircraftDefinition& d) {
  if (!*input::choice_name(input::configuration_field().choices, d.configuration))
    throw InvalidInput("configuration", "must be one of the three powered-lift configurations");
  input::check_fields(d, input::aircraft_fields());
  input::check_fields(d.lift_dumpers, input::increment_fields(), "lift_dumpers/");
  input::check_fields(d.engine_out_controls, input::increment_fields(), "engine_out_controls/");
  input::check_fields(d.takeoff_limits, input::alpha_limit_fields(), "takeoff_limits/");
  input::check_fields(d.landing_limits, input::alpha_limit_fields(), "landing_limits/");
  validate_aero_tables(d.aero_tables);
  validate_propulsion(d.propulsion);
  if (d.surface_friction) detail::validate(*d.surface_friction);
  if (d.brakes_and_tires) validate_brakes_and_tires(*d.brakes_and_tires);
}

std::shared_ptr<const Aircraft> Aircraft::build(AircraftDefinition definition) {
  validate(definition);
  return std::shared_ptr<const Aircraft>(new Aircraft(std::move(definition)));
}

Aircraft::Aircraft(AircraftDefinition d) : definition_(std::move(d)) {
  const AeroTableData& t = definition_.aero_tables;
  aero_ = AeroTable(t.alpha_deg, t.thrust_coefficient, t.flap_deg, t.lift_coefficient, t.drag_coefficient);
  const PropulsionData& p = definition_.propulsion;
  const auto& v = p.airspeed_kt;
  propulsion_.max_gross_thrust_lb = Table1D(v, p.max_gross_thrust_lb, "propulsion/max_gross_thrust_lb");
  propulsion_.ram_drag_lb = Table1D(v, p.ram_drag_lb, "propulsion/ram_drag_lb");
  propulsion_.idle_gross_thrust_lb = Table1D(v, p.idle_gross_thrust_lb, "propulsion/idle_gross_thrust_lb");
  propulsion_.slot_thrust_lb = table_or_zero(v, p.slot_thrust_lb, "propulsion/slot_thrust_lb");
  propulsion_.reverse_thrust_lb = table_or_zero(v, p.reverse_thrust_lb, "propulsion/reverse_thrust_lb");
  propulsion_.windmill_drag_lb = table_or_zero(v, p.windmill_drag_lb, "propulsion/windmill_drag_lb");
}

}  // namespace milstol
