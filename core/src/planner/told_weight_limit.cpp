// The heaviest weight with a TOLD decision speed on the runway.
#include "planner/told_phase.hpp"
#include "planner/weight_search.hpp"
#include "milstol/errors.hpp"

namespace milstol {

ToldWeightLimit told_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query, const ToldRules& rules,
                                  const SolveOptions& options) {
  const std::optional<Runway>& runway = query.conditions.runway;
  if (!runway || !runway->distances.takeoff_run_available_ft)
    throw InvalidInput("runway/distances/takeoff_run_available_ft", "is needed for a TOLD card (the runway it is for)");
  ToldRules takeoff_only = rules;
  takeoff_only.landing.reset();
  takeoff_only.landing_weight_lb.reset();
  ToldWeightLimit out = detail::search_weight_limit<ToldWeightLimit>(aircraft, query, takeoff_only, options,
                                                                     runway->distances.takeoff_run_available_ft);
  if (out.result && out.binding == BindingConstraint::decision_speed) {
    out.lower_bound = out.result->takeoff.decision.lower_set_by;
    out.upper_bound = out.result->takeoff.decision.upper_set_by;
  }
  return out;
}

}  // namespace milstol
