// How far the 1973 fixed-step answers are from converged ones: prints the
// table of docs/method.md ("Converged accuracy") from solver runs.
//   milstol_accuracy_report            markdown table on stdout
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

struct Case {
  std::string name;
  Conditions conditions;
  TakeoffRules takeoff_rules;
};

SolveOptions converged(double tolerance) {
  SolveOptions o;
  o.accuracy = {Accuracy::converged, tolerance};
  return o;
}

std::vector<Case> cases() {
  const Conditions sample = reference::sample_conditions();
  const TakeoffRules rules = reference::sample_takeoff_rules();
  TakeoffRules stall_rules = rules;  // VMCA out of the way: the stall speed sets liftoff
  stall_rules.vmca_kt = 0;
  stall_rules.vmcg_kt = 40;
  auto with = [&](double weight_lb, double altitude_ft, double headwind_kt, AtmosphereSpec day) {
    return Conditions{weight_lb, altitude_ft, headwind_kt, day};
  };
  return {
      {"report sample: 135,000 lb, 2,500 ft, hot day", sample, rules},
      {"115,000 lb, sea level, standard day", with(115000, 0, 0, {}), rules},
      {"155,000 lb, 5,000 ft, hot day", with(155000, 5000, 0, {DayType::hot}), rules},
      {"135,000 lb, 2,500 ft, hot day, 15 kt headwind", with(135000, 2500, 15, {DayType::hot}), rules},
      {"135,000 lb, 6,000 ft, 100 deg F", with(135000, 6000, 0, {DayType::user_temperature, 100}), rules},
      {"sample, liftoff speed set by the stall (VMCA 0, VMCG 40 kt)", sample, stall_rules},
  };
}

}  // namespace

int main() {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const LandingRules landing_rules = reference::sample_landing_rules();
  std::printf(
      "| Case | BFL 1973 (ft) | BFL converged (ft) | 1973 - converged (ft) | V1 1973 - converged (kt) | "
      "change at tolerance / 10 (ft) | landing 1973 (ft) | landing converged (ft) | 1973 - converged (ft) |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& k : cases()) {
    const TakeoffResult f = solve_takeoff(*aircraft, k.conditions, k.takeoff_rules);
    const TakeoffResult c = solve_takeoff(*aircraft, k.conditions, k.takeoff_rules, converged(1e-8));
    const TakeoffResult tight = solve_takeoff(*aircraft, k.conditions, k.takeoff_rules, converged(1e-9));
    const LandingResult lf = solve_landing(*aircraft, k.conditions, landing_rules);
    const LandingResult lc = solve_landing(*aircraft, k.conditions, landing_rules, converged(1e-8));
    const LandingResult l_tight = solve_landing(*aircraft, k.conditions, landing_rules, converged(1e-9));
    const double change = std::max(std::abs(c.balanced_field_length_ft - tight.balanced_field_length_ft),
                                   std::abs(lc.total_distance_ft - l_tight.total_distance_ft));
    std::printf("| %s | %.2f (%s) | %.3f (%s) | %+.3f | %+.4f | %.4f | %.2f | %.3f | %+.3f |\n", k.name.c_str(),
                f.balanced_field_length_ft, to_string(f.status), c.balanced_field_length_ft, to_string(c.status),
                f.balanced_field_length_ft - c.balanced_field_length_ft, f.v1_kt - c.v1_kt, change,
                lf.total_distance_ft, lc.total_distance_ft, lf.total_distance_ft - lc.total_distance_ft);
  }
  return 0;
}
