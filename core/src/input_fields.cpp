#include "milstol/input_fields.hpp"

#include <cmath>
#include <cstdio>

#include "milstol/errors.hpp"

namespace milstol::input {
namespace {

using P = Presence;

constexpr NumberField<Conditions> conditions[] = {
    {"weight_lb", &Conditions::weight_lb, "lb", "WT", above_up_to(0, 5e6), P::required, "Gross weight"},
    {"runway_altitude_ft", &Conditions::runway_altitude_ft, "ft", "HF", from_to(-5000, 40000), P::optional,
     "Runway altitude"},
    {"headwind_kt", &Conditions::headwind_kt, "kt", "VWK", from_to(-50, 100), P::optional, "Headwind"},
};

constexpr NumberField<TakeoffRules> takeoff_rules[] = {
    {"flap_deg", &TakeoffRules::flap_deg, "deg", "DFLP", from_to(-90, 90), P::optional, "Flap deflection"},
    {"liftoff_speed_ratio", &TakeoffRules::liftoff_speed_ratio, "", "VSC", above(0), P::optional,
     "Liftoff speed / VMCA"},
    {"liftoff_load_factor_increment", &TakeoffRules::liftoff_load_factor_increment, "g", "DGLO", from_to(0, 5),
     P::optional, "Liftoff load factor incr."},
    {"rolling_friction", &TakeoffRules::rolling_friction, "", "RCOEF", from_to(0, 1), P::optional,
     "Rolling friction"},
    {"braking_friction", &TakeoffRules::braking_friction, "", "BCOEF", from_to(0, 1), P::optional,
     "Braking friction"},
    {"vmcg_kt", &TakeoffRules::vmcg_kt, "kt", "VMCGK", above_up_to(0, 400), P::required,
     "VMCG, min. control ground"},
    {"vmca_kt", &TakeoffRules::vmca_kt, "kt", "VMCAK", from_to(0, 400), P::optional, "VMCA, min. control air"},
    {"rotation_rate_dps", &TakeoffRules::rotation_rate_dps, "deg/s", "ROTATN", above_up_to(0, 60), P::optional,
     "Rotation rate"},
    {"reaction_time_s", &TakeoffRules::reaction_time_s, "s", "TIMR", from_to(0, 60), P::optional, "Reaction time"},
    {"braking_delay_s", &TakeoffRules::braking_delay_s, "s", "TIMB", from_to(0, 60), P::optional,
     "Braking delay after reaction"},
    // Beyond the 1973 program (docs/method.md, "Rule sets", "Past liftoff").
    {"screen_height_ft", &TakeoffRules::screen_height_ft, "ft", "", from_to(1, 1000), P::optional, "Screen height"},
    {"climb_attitude_deg", &TakeoffRules::climb_attitude_deg, "deg", "", from_to(0.5, 45), P::optional,
     "Climb attitude"},
    {"v2_stall_margin", &TakeoffRules::v2_stall_margin, "", "", from_to(1, 2), P::optional, "V2 / VSR", "",
     Echo::when_set},
};

constexpr NumberField<LandingRules> landing_rules[] = {
    {"flap_deg", &LandingRules::flap_deg, "deg", "DFLP", from_to(-90, 90), P::optional, "Flap deflection"},
    {"obstacle_height_ft", &LandingRules::obstacle_height_ft, "ft", "HFOB", above_up_to(0, 2000), P::optional,
     "Obstacle height"},
    {"rotation_rate_dps", &LandingRules::rotation_rate_dps, "deg/s", "ROTATN", above_up_to(0, 60), P::optional,
     "Nosedown rate"},
    {"brake_delay_s", &LandingRules::brake_delay_s, "s", "TBRK", from_to(0, 60), P::optional, "Brake delay"},
    {"dumper_delay_s", &LandingRules::dumper_delay_s, "s", "TSP", from_to(0, 60), P::optional, "Lift dumper delay"},
    {"reverse_delay_s", &LandingRules::reverse_delay_s, "s", "TREV", from_to(0, 60), P::optional,
     "Reverse thrust delay"},
    {"approach_speed_ratio", &LandingRules::approach_speed_ratio, "", "APR", above_up_to(0, 5), P::optional,
     "Approach speed ratio"},
    {"obstacle_load_factor_increment", &LandingRules::obstacle_load_factor_increment, "g", "DGTH", from_to(0, 5),
     P::optional, "Obstacle load factor incr."},
    {"touchdown_load_factor_increment", &LandingRules::touchdown_load_factor_increment, "g", "DGTD", from_to(0, 5),
     P::optional, "Touchdown load factor incr."},
    {"rolling_friction", &LandingRules::rolling_friction, "", "RCOEF", from_to(0, 1), P::optional,
     "Rolling friction"},
    {"braking_friction", &LandingRules::braking_friction, "", "BCOEF", from_to(0, 1), P::optional,
     "Braking friction"},
    {"glide_slope_deg", &LandingRules::glide_slope_deg, "deg", "GAMMA", from_below(-45, 0), P::optional,
     "Glide slope"},
    {"max_sink_rate_fps", &LandingRules::max_sink_rate_fps, "ft/s", "RS", above_up_to(0, 100), P::optional,
     "Max. sink rate"},
    {"vmcg_kt", &LandingRules::vmcg_kt, "kt", "VMCGK", from_to(0, 400), P::optional, "VMCG"},
    {"vmca_kt", &LandingRules::vmca_kt, "kt", "VMCAK", from_to(0, 400), P::optional, "VMCA"},
    {"vref_stall_margin", &LandingRules::vref_stall_margin, "", "", from_to(1, 2), P::optional, "VREF / VSR0", "",
     Echo::when_set},
};

constexpr Choice<RuleSet> rule_sets[] = {{RuleSet::milstol_1973, "milstol-1973"}, {RuleSet::far_25, "far-25"}};
constexpr ChoiceField<TakeoffRules, RuleSet> takeoff_standard = {"standard", &TakeoffRules::standard, "", rule_sets,
                                                                 "Rule set", Echo::when_set};
constexpr ChoiceField<LandingRules, RuleSet> landing_standard = {"standard", &LandingRules::standard, "", rule_sets,
                                                                 "Rule set", Echo::when_set};

constexpr NumberField<WindFactors> wind_factors[] = {
    {"headwind", &WindFactors::headwind, "", "", from_to(0, 1), P::optional, "Headwind factor"},
    {"tailwind", &WindFactors::tailwind, "", "", from_to(1, 3), P::optional, "Tailwind factor"},
};

constexpr Choice<V1Choice> v1_choices[] = {{V1Choice::balanced, "balanced"},
                                           {V1Choice::lowest, "lowest"},
                                           {V1Choice::highest, "highest"},
                                           {V1Choice::given, "given"}};
constexpr ChoiceField<V1Selection, V1Choice> v1_choice = {"choice", &V1Selection::choice, "", v1_choices, "V1"};
constexpr NumberField<V1Selection> v1_numbers[] = {
    {"speed_kt", &V1Selection::speed_kt, "kt", "", from_to(1, 400), P::required, "V1", "choice=given"},
};

constexpr Choice<RotationReference> rotation_references[] = {{RotationReference::speed, "speed"},
                                                             {RotationReference::stall_speed, "stall_speed"},
                                                             {RotationReference::vmca, "vmca"}};
constexpr ChoiceField<RotationSpeed, RotationReference> rotation_reference = {
    "reference", &RotationSpeed::reference, "", rotation_references, "VR set by"};
// A speed in kt (1 to 400) or a ratio (0.5 to 3), by the reference: checked
// with it (conditions.cpp).
constexpr NumberField<RotationSpeed> rotation_numbers[] = {
    {"value", &RotationSpeed::value, "", "", any(), P::required, "VR (kt, or a ratio)"},
};

constexpr NumberField<Flare> flare_numbers[] = {
    {"initiation_height_ft", &Flare::initiation_height_ft, "ft", "", above_up_to(0, 2000), P::optional,
     "Flare height"},
    {"pitch_rate_dps", &Flare::pitch_rate_dps, "deg/s", "", from_to(0.1, 20), P::optional, "Flare pitch rate"},
    {"load_factor_increment", &Flare::load_factor_increment, "g", "", from_to(0.01, 1), P::optional,
     "Flare load factor incr."},
    {"touchdown_sink_rate_fps", &Flare::touchdown_sink_rate_fps, "ft/s", "", from_to(0, 20), P::optional,
     "Touchdown sink rate"},
};

constexpr NumberField<Runway> runway_numbers[] = {
    {"heading_deg", &Runway::heading_deg, "deg", "", from_to(0, 360), P::optional, "Runway heading"},
    {"slope_percent", &Runway::slope_percent, "%", "", from_to(-5, 5), P::optional, "Slope (uphill +)"},
};

constexpr NumberField<DeclaredDistances> distance_numbers[] = {
    {"takeoff_run_available_ft", &DeclaredDistances::takeoff_run_available_ft, "ft", "", above_up_to(0, 50000),
     P::optional, "TORA"},
    {"clearway_ft", &DeclaredDistances::clearway_ft, "ft", "", from_to(0, 50000), P::optional, "Clearway"},
    {"stopway_ft", &DeclaredDistances::stopway_ft, "ft", "", from_to(0, 50000), P::optional, "Stopway"},
    {"landing_distance_available_ft", &DeclaredDistances::landing_distance_available_ft, "ft", "",
     above_up_to(0, 50000), P::optional, "LDA"},
};

constexpr Choice<SurfaceCondition> surface_conditions[] = {{SurfaceCondition::dry, "dry"},
                                                           {SurfaceCondition::wet, "wet"}};
constexpr ChoiceField<Surface, SurfaceCondition> surface_condition = {"condition", &Surface::condition, "",
                                                                      surface_conditions, "Surface"};
// RCAM 0 (nil braking) is refused with its own message first (runway.cpp).
constexpr NumberField<Surface> surface_numbers[] = {
    {"rcr", &Surface::rcr, "", "", whole_from_to(1, 26), P::optional, "RCR"},
    {"rcam", &Surface::rcam, "", "", whole_from_to(1, 6), P::optional, "RCAM code"},
    {"braking_friction", &Surface::braking_friction, "", "", from_to(0, 1), P::optional, "Braking friction"},
};

constexpr NumberField<Wind> wind_numbers[] = {
    {"from_deg", &Wind::from_deg, "deg", "", from_to(0, 360), P::required, "Wind from"},
    {"speed_kt", &Wind::speed_kt, "kt", "", from_to(0, 100), P::required, "Wind speed"},
    {"gust_kt", &Wind::gust_kt, "kt", "", from_to(0, 150), P::optional, "Gust"},
};

constexpr Choice<PressureUnit> pressure_units[] = {{PressureUnit::inHg, "inHg"}, {PressureUnit::hPa, "hPa"}};
constexpr ChoiceField<FieldPressure, PressureUnit> pressure_unit = {"unit", &FieldPressure::unit, "", pressure_units,
                                                                    "Altimeter unit"};
// The altimeter setting's range is its unit's: 25-32.5 inHg, 846-1100 hPa
// (the same span of pressures, rounded outwards).
constexpr UnitRange altimeter_ranges[] = {{"inHg", from_to(25.0, 32.5)}, {"hPa", from_to(846.0, 1100.0)}};
constexpr NumberField<FieldPressure> field_numbers[] = {
    {"elevation_ft", &FieldPressure::elevation_ft, "ft", "", from_to(-1500, 40000), P::required, "Field elevation"},
    {"altimeter_setting", &FieldPressure::altimeter_setting, "", "", any(), P::required, "Altimeter setting", "",
     Echo::always, altimeter_ranges},
};

constexpr Choice<TemperatureUnit> temperature_units[] = {{TemperatureUnit::F, "F"}, {TemperatureUnit::C, "C"}};
constexpr ChoiceField<Temperature, TemperatureUnit> temperature_unit = {"unit", &Temperature::unit, "",
                                                                        temperature_units, "Temperature unit"};
// The value's range is its unit's: the -100 to 160 deg F of the day's
// temperature, -73 to 71 deg C.
constexpr UnitRange temperature_ranges[] = {{"F", from_to(-100.0, 160.0)}, {"C", from_to(-73.0, 71.0)}};
constexpr NumberField<Temperature> temperature_numbers[] = {
    {"value", &Temperature::value, "", "", any(), P::required, "Temperature", "", Echo::always, temperature_ranges},
};

constexpr NumberField<AtmosphereSpec> atmosphere[] = {
    {"temperature_F", &AtmosphereSpec::temperature_F, "°F", "TEMF", from_to(-100, 160), P::required,
     "Temperature", "day=temperature"},
};

constexpr Choice<DayType> days[] = {
    {DayType::standard, "standard"}, {DayType::tropic, "tropic"}, {DayType::polar, "polar"},
    {DayType::hot, "hot"},           {DayType::cold, "cold"},     {DayType::user_temperature, "temperature"},
};
constexpr ChoiceField<AtmosphereSpec, DayType> day = {"day", &AtmosphereSpec::day, "IATM", days, "Atmosphere"};

constexpr NumberField<AccuracyOptions> accuracy[] = {
    {"tolerance", &AccuracyOptions::tolerance, "", "", from_to(1e-12, 1e-3), P::optional, "Tolerance",
     "mode=converged"},
};
constexpr Choice<Accuracy> accuracy_modes[] = {{Accuracy::faithful, "faithful"}, {Accuracy::converged, "converged"}};
constexpr ChoiceField<AccuracyOptions, Accuracy> accuracy_mode = {"mode", &AccuracyOptions::mode, "", accuracy_modes,
                                                                  "Integration"};

constexpr NumberField<AircraftDefinition> aircraft[] = {
    {"max_crosswind_kt", &AircraftDefinition::max_crosswind_kt, "kt", "", from_to(1, 100), P::optional,
     "Max. demonstrated crosswind"},
    {"wing_area_ft2", &AircraftDefinition::wing_area_ft2, "ft2", "S", above(0), P::required, "Wing area"},
    {"wing_span_ft", &AircraftDefinition::wing_span_ft, "ft", "BW", at_least(0), P::optional, "Wing span"},
    {"quarter_chord_height_ft", &AircraftDefinition::quarter_chord_height_ft, "ft", "C4HT", at_least(0),
     P::optional, "Quarter-chord height"},
    {"wing_incidence_deg", &AircraftDefinition::wing_incidence_deg, "deg", "WINCD", from_to(-30, 30), P::optional,
     "Wing incidence"},
    {"flat_plate_drag_area_ft2", &AircraftDefinition::flat_plate_drag_area_ft2, "ft2", "FBP", at_least(0),
     P::optional, "Flat-plate drag area"},
};
constexpr Choice<Configuration> configurations[] = {
    {Configuration::mechanical_flap_vectored_thrust, "mechanical_flap_vectored_thrust"},
    {Configuration::externally_blown_flap, "externally_blown_flap"},
    {Configuration::internally_blown_flap, "internally_blown_flap"},
};
constexpr ChoiceField<AircraftDefinition, Configuration> configuration = {
    "configuration", &AircraftDefinition::configuration, "JFIG", configurations, "Configuration"};

constexpr NumberField<AlphaLimits> alpha_limits[] = {
    {"stall_alpha_deg", &AlphaLimits::stall_alpha_deg, "deg", "ACLMD", from_to(-90, 90), P::required,
     "Stall angle of attack"},
    {"max_alpha_deg", &AlphaLimits::max_alpha_deg, "deg", "ALPMX", from_to(-90, 90), P::required,
     "Max. angle of attack"},
    {"ground_contact_alpha_deg", &AlphaLimits::ground_contact_alpha_deg, "deg", "GALMX", from_to(0, 90),
     P::required, "Ground-contact angle"},
};

constexpr NumberField<CoefficientIncrement> increments[] = {
    {"delta_cl", &CoefficientIncrement::delta_cl, "", "", any(), P::optional, "Lift coefficient increment"},
    {"delta_cd", &CoefficientIncrement::delta_cd, "", "", any(), P::optional, "Drag coefficient increment"},
};

constexpr NumberField<PropulsionData> propulsion[] = {
    {"engine_count", &PropulsionData::engine_count, "", "ENGNO", whole_from_to(2, 16), P::optional, "Engines"},
    {"scale", &PropulsionData::scale, "", "SCALE", above(0), P::optional, "Thrust scale"},
    {"thrust_incidence_deg", &PropulsionData::thrust_incidence_deg, "deg", "THID", from_to(-90, 90), P::optional,
     "Thrust incidence"},
};
constexpr Choice<ReverseMode> reverse_modes[] = {
    {ReverseMode::none, "none"},
    {ReverseMode::all_engines, "all_engines"},
    {ReverseMode::engine_out_symmetric, "engine_out_symmetric"},
};
constexpr ChoiceField<PropulsionData, ReverseMode> reverse_mode = {"reverse_mode", &PropulsionData::reverse_mode,
                                                                   "NENG", reverse_modes, "Reverse thrust"};

constexpr NumberField<SurfaceFrictionData> surface_friction_numbers[] = {
    {"dry_braking_friction", &SurfaceFrictionData::dry_braking_friction, "", "", from_to(0.01, 1), P::optional,
     "Dry braking friction"},
    {"max_tire_pressure_psi", &SurfaceFrictionData::max_tire_pressure_psi, "psi", "", from_to(10, 300), P::optional,
     "Max. tire pressure"},
    {"antiskid_efficiency", &SurfaceFrictionData::antiskid_efficiency, "", "", from_to(0.05, 1), P::optional,
     "Anti-skid efficiency"},
};
constexpr Choice<AntiskidSystem> antiskid_systems[] = {{AntiskidSystem::on_off, "on_off"},
                                                       {AntiskidSystem::quasi_modulating, "quasi_modulating"},
                                                       {AntiskidSystem::fully_modulating, "fully_modulating"}};
constexpr ChoiceField<SurfaceFrictionData, AntiskidSystem> antiskid = {"antiskid", &SurfaceFrictionData::antiskid, "",
                                                                       antiskid_systems, "Anti-skid system"};

constexpr NumberField<BrakesAndTires> brakes_and_tires_numbers[] = {
    {"brake_energy_limit_ft_lb", &BrakesAndTires::brake_energy_limit_ft_lb, "ft-lb", "", from_to(1e4, 1e9),
     P::optional, "Brake energy limit, per brake"},
    {"braked_wheels", &BrakesAndTires::braked_wheels, "", "", whole_from_to(1, 64), P::optional, "Braked wheels"},
    {"tire_speed_limit_kt", &BrakesAndTires::tire_speed_limit_kt, "kt", "", from_to(50, 400), P::optional,
     "Tire speed limit (ground speed)"},
};

// A bound as the messages print it: 400, 0.1, 1e-12, 5000000.
std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  return text;
}

}  // namespace

std::span<const NumberField<Conditions>> condition_fields() { return conditions; }
std::span<const NumberField<TakeoffRules>> takeoff_rule_fields() { return takeoff_rules; }
std::span<const NumberField<LandingRules>> landing_rule_fields() { return landing_rules; }
std::span<const NumberField<AtmosphereSpec>> atmosphere_fields() { return atmosphere; }
const ChoiceField<AtmosphereSpec, DayType>& day_field() { return day; }
std::span<const NumberField<AccuracyOptions>> accuracy_fields() { return accuracy; }
const ChoiceField<AccuracyOptions, Accuracy>& accuracy_mode_field() { return accuracy_mode; }
std::span<const NumberField<AircraftDefinition>> aircraft_fields() { return aircraft; }
const ChoiceField<AircraftDefinition, Configuration>& configuration_field() { return configuration; }
std::span<const NumberField<AlphaLimits>> alpha_limit_fields() { return alpha_limits; }
std::span<const NumberField<CoefficientIncrement>> increment_fields() { return increments; }
std::span<const NumberField<PropulsionData>> propulsion_fields() { return propulsion; }
const ChoiceField<PropulsionData, ReverseMode>& reverse_mode_field() { return reverse_mode; }
const ChoiceField<TakeoffRules, RuleSet>& takeoff_standard_field() { return takeoff_standard; }
const ChoiceField<LandingRules, RuleSet>& landing_standard_field() { return landing_standard; }
std::span<const NumberField<WindFactors>> wind_factor_fields() { return wind_factors; }
const ChoiceField<V1Selection, V1Choice>& v1_choice_field() { return v1_choice; }
std::span<const NumberField<V1Selection>> v1_fields() { return v1_numbers; }
const ChoiceField<RotationSpeed, RotationReference>& rotation_reference_field() { return rotation_reference; }
std::span<const NumberField<RotationSpeed>> rotation_speed_fields() { return rotation_numbers; }
std::span<const NumberField<Flare>> flare_fields() { return flare_numbers; }
std::span<const NumberField<Runway>> runway_fields() { return runway_numbers; }
std::span<const NumberField<DeclaredDistances>> declared_distance_fields() { return distance_numbers; }
const ChoiceField<Surface, SurfaceCondition>& surface_condition_field() { return surface_condition; }
std::span<const NumberField<Surface>> surface_fields() { return surface_numbers; }
std::span<const NumberField<Wind>> wind_fields() { return wind_numbers; }
const ChoiceField<FieldPressure, PressureUnit>& pressure_unit_field() { return pressure_unit; }
std::span<const NumberField<FieldPressure>> field_pressure_fields() { return field_numbers; }
const ChoiceField<Temperature, TemperatureUnit>& temperature_unit_field() { return temperature_unit; }
std::span<const NumberField<Temperature>> temperature_fields() { return temperature_numbers; }
std::span<const NumberField<SurfaceFrictionData>> surface_friction_fields() { return surface_friction_numbers; }
const ChoiceField<SurfaceFrictionData, AntiskidSystem>& antiskid_field() { return antiskid; }
std::span<const NumberField<BrakesAndTires>> brakes_and_tires_fields() { return brakes_and_tires_numbers; }

std::string rule_text(const Range& r) {
  const std::string lo = number_text(r.min), hi = number_text(r.max);
  if (r.whole) return "must be a whole number from " + lo + " to " + hi;
  if (r.lower == Bound::inclusive && r.upper == Bound::inclusive) return "must be between " + lo + " and " + hi;
  std::string text;
  if (r.lower != Bound::none) text = (r.lower == Bound::exclusive ? "> " : ">= ") + lo;
  if (r.upper != Bound::none)
    text += (text.empty() ? "" : " and ") + std::string(r.upper == Bound::exclusive ? "< " : "at most ") + hi;
  return text.empty() ? "must be a finite number" : "must be " + text;
}

bool keeps(const Range& r, double v) {
  if (!std::isfinite(v)) return false;
  if (r.lower == Bound::inclusive && v < r.min) return false;
  if (r.lower == Bound::exclusive && !(v > r.min)) return false;
  if (r.upper == Bound::inclusive && v > r.max) return false;
  if (r.upper == Bound::exclusive && !(v < r.max)) return false;
  return !r.whole || v == std::floor(v);
}

template <class Struct>
void check_fields(const Struct& s, std::span<const NumberField<Struct>> fields, const std::string& prefix) {
  for (const NumberField<Struct>& f : fields) {
    const std::optional<double> v = value_of(s, f.member);
    if (!v) continue;  // an optional input not given
    if (!std::isfinite(*v)) throw InvalidInput(prefix + f.name, "must be a finite number");
    if (!keeps(f.range, *v)) throw InvalidInput(prefix + f.name, rule_text(f.range));
  }
}

template void check_fields(const Conditions&, std::span<const NumberField<Conditions>>, const std::string&);
template void check_fields(const TakeoffRules&, std::span<const NumberField<TakeoffRules>>, const std::string&);
template void check_fields(const LandingRules&, std::span<const NumberField<LandingRules>>, const std::string&);
template void check_fields(const AtmosphereSpec&, std::span<const NumberField<AtmosphereSpec>>, const std::string&);
template void check_fields(const AccuracyOptions&, std::span<const NumberField<AccuracyOptions>>, const std::string&);
template void check_fields(const AircraftDefinition&, std::span<const NumberField<AircraftDefinition>>,
                           const std::string&);
template void check_fields(const AlphaLimits&, std::span<const NumberField<AlphaLimits>>, const std::string&);
template void check_fields(const CoefficientIncrement&, std::span<const NumberField<CoefficientIncrement>>,
                           const std::string&);
template void check_fields(const PropulsionData&, std::span<const NumberField<PropulsionData>>, const std::string&);
template void check_fields(const WindFactors&, std::span<const NumberField<WindFactors>>, const std::string&);
template void check_fields(const V1Selection&, std::span<const NumberField<V1Selection>>, const std::string&);
template void check_fields(const RotationSpeed&, std::span<const NumberField<RotationSpeed>>, const std::string&);
template void check_fields(const Flare&, std::span<const NumberField<Flare>>, const std::string&);
template void check_fields(const Runway&, std::span<const NumberField<Runway>>, const std::string&);
template void check_fields(const DeclaredDistances&, std::span<const NumberField<DeclaredDistances>>,
                           const std::string&);
template void check_fields(const Surface&, std::span<const NumberField<Surface>>, const std::string&);
template void check_fields(const Wind&, std::span<const NumberField<Wind>>, const std::string&);
template void check_fields(const FieldPressure&, std::span<const NumberField<FieldPressure>>, const std::string&);
template void check_fields(const Temperature&, std::span<const NumberField<Temperature>>, const std::string&);
template void check_fields(const SurfaceFrictionData&, std::span<const NumberField<SurfaceFrictionData>>,
                           const std::string&);
template void check_fields(const BrakesAndTires&, std::span<const NumberField<BrakesAndTires>>, const std::string&);

}  // namespace milstol::input
