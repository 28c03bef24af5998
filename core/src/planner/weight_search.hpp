#pragma once
// The field-length-limited weight search, written once for the takeoff and
// the landing: a safeguarded bracketing root search on
// f(W) = distance(W) - distance available.
#include <algorithm>
#include <optional>
#include <string>

#include "planner/limits.hpp"
#include "planner/phase.hpp"
#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "validation.hpp"

namespace milstol::detail {

// `declared`: the phase's declared distance on the runway (TORA, LDA).
inline void validate_query(const WeightLimitQuery& q, const std::optional<double>& declared) {
  if (declared && q.distance_available_ft != 0.0)
    throw InvalidInput("distance_available_ft", "must be 0 with the runway's declared distances (give one or the other)");
  if (!declared) check::positive(q.distance_available_ft, "distance_available_ft");
  check::positive(q.min_weight_lb, "min_weight_lb");
  check::finite(q.max_weight_lb, "max_weight_lb");
  if (!(q.max_weight_lb > q.min_weight_lb)) throw InvalidInput("max_weight_lb", "must be > min_weight_lb");
  check::positive(q.weight_tolerance_lb, "weight_tolerance_lb");
  if (q.min_climb_rate_fpm) check::finite(*q.min_climb_rate_fpm, "min_climb_rate_fpm");
  Conditions c = q.conditions;
  c.weight_lb = q.min_weight_lb;
  validate(c);
  c.weight_lb = q.max_weight_lb;
  try {
    validate(c);
  } catch (const InvalidInput& e) {
    if (e.field() != "weight_lb") throw;
    throw InvalidInput("max_weight_lb", e.rule());
  }
}

// Below this margin (ft) the lighter end is as close to the distance
// available as is worth getting: the search stops there.
inline constexpr double close_enough_ft = 0.25;

// Limit is TakeoffWeightLimit or LandingWeightLimit (the same fields).
template <class Limit, class Rules>
Limit search_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& q, const Rules& rules,
                          const SolveOptions& options, const std::optional<double>& declared) {
  validate_query(q, declared);
  validate(rules);
  using Result = decltype(solve(aircraft, q.conditions, rules, options));
  struct Probe {
    double weight_lb = 0;
    Result result;
    Verdict verdict;
  };
  Limit out;
  auto run = [&](double weight_lb, bool history) {
    ++out.solver_runs;
    Conditions c = q.conditions;
    c.weight_lb = weight_lb;
    SolveOptions o = options;
    o.record_history = history;
    return solve(aircraft, c, rules, o);
  };
  // The probes run without history; the reported one is run again with it
  // when asked (runs are deterministic, so the figures are the same).
  auto probe = [&](double weight_lb) {
    Probe p{weight_lb, run(weight_lb, false), {}};
    p.verdict = judge(p.result, q);
    return p;
  };
  // Called after out.status is set: a history run that meets the deadline
  // leaves the summary in place and says so.
  auto report_fit = [&](Probe& fit, bool history) {
    out.weight_lb = fit.weight_lb;
    if (history) {
      Result with_history = run(fit.weight_lb, true);
      if (!read(with_history).deadline) fit.result = std::move(with_history);
      else out.status = WeightLimitStatus::deadline_exceeded;
    }
    out.result = std::move(fit.result);
  };
  auto report_next = [&](const Probe& no_fit) {
    out.next_weight_lb = no_fit.weight_lb;
    out.next_distance_ft = no_fit.verdict.reading.solved ? no_fit.verdict.reading.distance_ft : 0.0;
    out.binding = *no_fit.verdict.failure;
    if (out.binding == BindingConstraint::solver_status || out.binding == BindingConstraint::climb_gradient)
      if (!no_fit.verdict.reading.solved) out.binding_status = no_fit.verdict.reading.status;
  };

  Probe lo = probe(q.min_weight_lb);
  if (lo.verdict.reading.deadline) {
    out.status = WeightLimitStatus::deadline_exceeded;
    return out;
  }
  if (lo.verdict.failure) {
    out.status = WeightLimitStatus::none_fits;
    report_next(lo);
    out.binding_status = lo.verdict.reading.status;
    out.binding_limits = {out.binding};
    return out;
  }
  Probe hi = probe(q.max_weight_lb);
  if (hi.verdict.reading.deadline) {
    out.status = WeightLimitStatus::deadline_exceeded;  // past the deadline: no history run
    report_fit(lo, false);
    return out;
  }
  if (!hi.verdict.failure) {
    out.status = WeightLimitStatus::max_weight_fits;
    out.binding = BindingConstraint::max_weight;
    out.binding_limits = {out.binding};
    report_fit(hi, options.record_history);
    return out;
  }

  // Illinois: when the same end survives two secant steps running, its
  // excess is halved so that the next point falls past the root. Bisection
  // when the heavier end has no distance to step on, or after two secant
  // steps that each kept more than half the bracket (a jump in the distance).
  const double tol = q.weight_tolerance_lb;
  double scaled_lo = 0, scaled_hi = 0;
  int last_side = 0;  // -1: the lighter end moved last, +1: the heavier; 0: secant restarts
  int slow_steps = 0;
  while (hi.weight_lb - lo.weight_lb > tol && lo.verdict.slack_ft > close_enough_ft) {
    const double width = hi.weight_lb - lo.weight_lb;
    const BindingConstraint limit = *hi.verdict.failure;
    const bool secant = hi.verdict.steppable && slow_steps < 2;
    double w = 0.5 * (lo.weight_lb + hi.weight_lb);
    if (secant) {
      if (last_side == 0) {
        scaled_lo = lo.verdict.excess(limit);
        scaled_hi = hi.verdict.excess(limit);
      }
      if (scaled_hi > scaled_lo) w = lo.weight_lb - width * scaled_lo / (scaled_hi - scaled_lo);
      w = std::clamp(w, lo.weight_lb + 0.5 * tol, hi.weight_lb - 0.5 * tol);
    } else {
      slow_steps = 0;
      last_side = 0;
    }
    Probe p = probe(w);
    if (p.verdict.reading.deadline) {
      out.status = WeightLimitStatus::deadline_exceeded;
      report_next(hi);
      report_fit(lo, false);
      return out;
    }
    const int side = p.verdict.failure ? +1 : -1;
    (side > 0 ? hi : lo) = std::move(p);
    if (!secant) continue;
    if (*hi.verdict.failure != limit || !hi.verdict.steppable) {
      last_side = 0;  // the heavier end now fails for another reason
    } else {
      if (side > 0) scaled_hi = hi.verdict.excess(limit);
      else scaled_lo = lo.verdict.excess(limit);
      if (side == last_side) (side > 0 ? scaled_lo : scaled_hi) *= 0.5;
      last_side = side;
    }
    slow_steps = hi.weight_lb - lo.weight_lb > 0.5 * width ? slow_steps + 1 : 0;
  }

  out.status = WeightLimitStatus::found;
  report_next(hi);
  out.binding_limits = binding_limits(out.binding, lo.verdict);
  out.distance_jumps = hi.verdict.reading.solved && hi.weight_lb - lo.weight_lb <= tol &&
                       hi.verdict.reading.distance_ft - lo.verdict.reading.distance_ft > jump_threshold_ft;
  report_fit(lo, options.record_history);
  return out;
}

}  // namespace milstol::detail
