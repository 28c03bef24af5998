#include "milstol/solver.hpp"

namespace milstol {

std::vector<MatrixCase> solve_matrix(const Aircraft& aircraft, const MatrixRequest& request,
                                     const TakeoffRules* takeoff_rules, const LandingRules* landing_rules,
                                     const SolveOptions& options) {
  std::vector<MatrixCase> cases;
  cases.reserve(request.weights_lb.size() * request.runway_altitudes_ft.size());
  for (double altitude_ft : request.runway_altitudes_ft) {
    for (double weight_lb : request.weights_lb) {
      MatrixCase c;
      c.conditions = Conditions{weight_lb, altitude_ft, request.headwind_kt, request.atmosphere};
      c.conditions.runway = request.runway;
      c.conditions.wind = request.wind;
      if (takeoff_rules) c.takeoff = solve_takeoff(aircraft, c.conditions, *takeoff_rules, options);
      if (landing_rules) c.landing = solve_landing(aircraft, c.conditions, *landing_rules, options);
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

}  // namespace milstol
