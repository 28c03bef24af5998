#include "milstol/conditions.hpp"
#include "milstol/errors.hpp"
#include "milstol/solver.hpp"

#include "milstol/input_fields.hpp"
#include "validation.hpp"

namespace milstol {

namespace {

template <class T>
void validate_nested(const T& value, const char* prefix) {
  try {
    validate(value);
  } catch (const InvalidInput& e) {
    throw e.nested_in(prefix);
  }
}

void validate_rule_set(RuleSet r) {
  if (r != RuleSet::milstol_1973 && r != RuleSet::far_25)
    throw InvalidInput("standard", "must be milstol-1973 or far-25");
}

// Under far-25 a factor may be more conservative than FAR 25.105(d)(1) and
// 25.125(f), never less.
void validate_wind_factors(const WindFactors& f, RuleSet r) {
  input::check_fields(f, input::wind_factor_fields(), "wind_factors/");
  if (r != RuleSet::far_25) return;
  if (f.headwind > 0.5) throw InvalidInput("wind_factors/headwind", "must be <= 0.5 under far-25 (FAR 25.105(d)(1))");
  if (f.tailwind < 1.5) throw InvalidInput("wind_factors/tailwind", "must be >= 1.5 under far-25 (FAR 25.105(d)(1))");
}

}  // namespace

// The ranges are the field lists' (milstol/input_fields.hpp); what a range
// cannot say, and the runway and rule-set inputs (nested and optional), are
// checked here after them.
void validate(const Conditions& c) {
  input::check_fields(c, input::condition_fields());
  if (c.field) {
    validate_nested(*c.field, "field");
    if (c.runway_altitude_ft != 0.0)
      throw InvalidInput("runway_altitude_ft", "must be 0 with a field elevation and altimeter setting (give one or the other)");
  }
  if (c.temperature) {
    validate_nested(*c.temperature, "temperature");
    if (c.atmosphere.day != DayType::standard)
      throw InvalidInput("atmosphere/day", "must be left standard with a temperature (give one or the other)");
  }
  const Conditions n = normalized(c);
  const char* altitude_field = c.field ? "field" : "runway_altitude_ft";
  check_altitude(n.runway_altitude_ft, n.atmosphere, altitude_field);
  if (c.field && n.runway_altitude_ft > 40000.0) throw InvalidInput("field", "must be <= 40000 ft for a runway");
  if (c.atmosphere.day == DayType::user_temperature)
    input::check_fields(c.atmosphere, input::atmosphere_fields(), "atmosphere/");
  if (c.runway) validate_nested(*c.runway, "runway");
  if (c.wind) {
    validate_nested(*c.wind, "wind");
    if (!c.runway || !c.runway->heading_deg)
      throw InvalidInput("runway/heading_deg", "is needed to resolve the wind into head and cross components");
    if (c.headwind_kt != 0.0) throw InvalidInput("headwind_kt", "must be 0 with a wind (give one or the other)");
  }
}

Conditions normalized(const Conditions& c) {
  if (!c.field && !c.temperature) return c;
  Conditions n = c;
  if (c.field) {
    n.runway_altitude_ft = pressure_altitude_ft(*c.field);
    n.field.reset();
  }
  if (c.temperature) {
    n.atmosphere = {DayType::user_temperature, fahrenheit(*c.temperature)};
    n.temperature.reset();
  }
  return n;
}

void validate(const TakeoffRules& r) {
  input::check_fields(r, input::takeoff_rule_fields());
  validate_rule_set(r.standard);
  if (r.wind_factors) validate_wind_factors(*r.wind_factors, r.standard);
  const bool civil = r.standard == RuleSet::far_25;
  if (r.v1.choice != V1Choice::balanced && !civil) throw InvalidInput("v1/choice", "is chosen only under far-25");
  if (r.v1.choice == V1Choice::given) input::check_fields(r.v1, input::v1_fields(), "v1/");
  if (r.rotation_speed) {
    if (!civil) throw InvalidInput("rotation_speed", "is given only under far-25 (milstol-1973 integrates back from VLOF)");
    if (r.rotation_speed->reference == RotationReference::speed)
      check::within(r.rotation_speed->value, 1.0, 400.0, "rotation_speed/value");
    else
      check::within(r.rotation_speed->value, 0.5, 3.0, "rotation_speed/value");
    if (r.rotation_speed->reference == RotationReference::vmca && !(r.vmca_kt > 0.0))
      throw InvalidInput("rotation_speed/reference", "vmca needs vmca_kt > 0");
  }
}

void validate(const LandingRules& r) {
  input::check_fields(r, input::landing_rule_fields());
  validate_rule_set(r.standard);
  if (r.wind_factors) validate_wind_factors(*r.wind_factors, r.standard);
  if (r.flare) {
    if (r.standard != RuleSet::far_25) throw InvalidInput("flare", "is flown only under far-25 (milstol-1973 lands without one)");
    const Flare& f = *r.flare;
    input::check_fields(f, input::flare_fields(), "flare/");
    if (f.initiation_height_ft > r.obstacle_height_ft)
      throw InvalidInput("flare/initiation_height_ft", "must be <= obstacle_height_ft");
    if (f.pitch_rate_dps.has_value() == f.load_factor_increment.has_value())
      throw InvalidInput("flare", "give one of pitch_rate_dps and load_factor_increment");
  }
}

void validate(const AccuracyOptions& a) {
  if (a.mode == Accuracy::converged) input::check_fields(a, input::accuracy_fields());
}

const char* to_string(RuleSet r) {
  switch (r) {
    case RuleSet::milstol_1973: return "milstol-1973";
    case RuleSet::far_25: return "far-25";
  }
  return "unknown";
}

const char* to_string(V1Choice c) {
  switch (c) {
    case V1Choice::balanced: return "balanced";
    case V1Choice::lowest: return "lowest";
    case V1Choice::highest: return "highest";
    case V1Choice::given: return "given";
  }
  return "unknown";
}

}  // namespace milstol
