#include "planner/weight_search.hpp"

namespace milstol {

TakeoffWeightLimit takeoff_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query,
                                        const TakeoffRules& rules, const SolveOptions& options) {
  const std::optional<Runway>& runway = query.conditions.runway;
  return detail::search_weight_limit<TakeoffWeightLimit>(
      aircraft, query, rules, options, runway ? runway->distances.takeoff_run_available_ft : std::nullopt);
}

LandingWeightLimit landing_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query,
                                        const LandingRules& rules, const SolveOptions& options) {
  const std::optional<Runway>& runway = query.conditions.runway;
  return detail::search_weight_limit<LandingWeightLimit>(
      aircraft, query, rules, options, runway ? runway->distances.landing_distance_available_ft : std::nullopt);
}

}  // namespace milstol
