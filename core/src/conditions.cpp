#include "milstol/conditions.hpp"
#include "milstol/solver.hpp"

#include "milstol/input_fields.hpp"
#include "validation.hpp"

namespace milstol {

// The ranges are the field lists' (milstol/input_fields.hpp); what a range
// cannot say is checked here after them.
void validate(const Conditions& c) {
  input::check_fields(c, input::condition_fields());
  check_altitude(c.runway_altitude_ft, c.atmosphere, "runway_altitude_ft");
  if (c.atmosphere.day == DayType::user_temperature)
    input::check_fields(c.atmosphere, input::atmosphere_fields(), "atmosphere/");
}

void validate(const TakeoffRules& r) { input::check_fields(r, input::takeoff_rule_fields()); }

void validate(const LandingRules& r) { input::check_fields(r, input::landing_rule_fields()); }

void validate(const AccuracyOptions& a) {
  if (a.mode == Accuracy::converged) input::check_fields(a, input::accuracy_fields());
}

}  // namespace milstol
