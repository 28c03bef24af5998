// What a TOLD card may be asked under (docs/method.md, "TOLD").
#include "milstol/errors.hpp"
#include "milstol/told.hpp"

namespace milstol {
namespace {

template <class Rules>
void validate_military(const Rules& rules, const std::string& prefix) {
  try {
    validate(rules);
  } catch (const InvalidInput& e) {
    throw e.nested_in(prefix);
  }
  if (rules.standard != RuleSet::milstol_1973)
    throw InvalidInput(prefix + "/standard", "must be milstol-1973: a TOLD card is computed under the military rules");
}

}  // namespace

void validate(const ToldRules& r) {
  validate_military(r.takeoff, "takeoff_rules");
  if (r.landing) validate_military(*r.landing, "landing_rules");
  if (r.landing_weight_lb) {
    if (!r.landing) throw InvalidInput("landing_weight_lb", "needs landing_rules (it is the landing's weight)");
    Conditions c;
    c.weight_lb = *r.landing_weight_lb;
    try {
      validate(c);
    } catch (const InvalidInput& e) {
      throw InvalidInput("landing_weight_lb", e.rule());
    }
  }
}

}  // namespace milstol
