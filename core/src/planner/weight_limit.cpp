#include "planner/weight_search.hpp"

namespace milstol {

TakeoffWeightLimit takeoff_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query,
                                        const TakeoffRules& rules, const SolveOptions& options) {
  return detail::search_weight_limit<TakeoffWeightLimit>(aircraft, query, rules, options);
}

LandingWeightLimit landing_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query,
                                        const LandingRules& rules, const SolveOptions& options) {
  return detail::search_weight_limit<LandingWeightLimit>(aircraft, query, rules, options);
}

}  // namespace milstol
