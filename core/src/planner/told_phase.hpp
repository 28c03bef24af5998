#pragma once
// The TOLD card as a phase of the weight-limit search (planner/phase.hpp,
// planner/limits.hpp): its solve, reading and verdict. Include it before
// planner/weight_search.hpp, whose template finds these overloads by
// ordinary lookup.
#include "planner/limits.hpp"
#include "milstol/told.hpp"

namespace milstol::detail {

inline ToldCard solve(const Aircraft& aircraft, const Conditions& conditions, const ToldRules& rules,
                      const SolveOptions& options) {
  return solve_told(aircraft, conditions, rules, options);
}

inline Reading read(const ToldCard& card) {
  const bool computed = card.status == ToldStatus::ok || card.status == ToldStatus::no_decision_speed;
  const bool balanced_field = card.takeoff.status == TakeoffStatus::balanced ||
                              card.takeoff.status == TakeoffStatus::balanced_at_vmcg;
  return {computed, card.status == ToldStatus::deadline_exceeded, card.takeoff.critical_field_length.ft,
          card.takeoff.engine_out_climb.climb_rate_fpm,
          balanced_field ? to_string(card.status) : to_string(card.takeoff.status)};
}

// The decision speed's excess is lower - upper (kt): > 0 without an S1.
inline Verdict judge(const ToldCard& card, const WeightLimitQuery& q) {
  Verdict v = first_verdict(read(card), card.runway, BindingConstraint::solver_status);
  if (v.failure) return v;
  const DecisionSpeed& d = card.takeoff.decision;
  v.set(BindingConstraint::decision_speed, d.status == DecisionStatus::exists ? d.lower.kt - d.upper.kt : d.shortfall_kt,
        false);
  std::optional<BindingConstraint> climb;
  if (q.min_climb_rate_fpm) {
    v.set(BindingConstraint::climb_rate, *q.min_climb_rate_fpm - card.takeoff.engine_out_climb.climb_rate_fpm, false);
    climb = BindingConstraint::climb_rate;
  }
  v.decide({BindingConstraint::decision_speed}, climb);
  // No go speed up to VR: no S1, by an amount the secant cannot step on.
  if (d.status == DecisionStatus::no_go_speed) {
    v.failure = BindingConstraint::decision_speed;
    v.steppable = false;
  }
  return v;
}

}  // namespace milstol::detail
