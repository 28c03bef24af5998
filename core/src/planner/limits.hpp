#pragma once
// How one run stands against a weight-limit query: which limits it breaks,
// by how much (what the search steps on), and how much room the distance
// limits leave. Written per phase and rule set.
#include <algorithm>
#include <array>
#include <limits>
#include <optional>

#include "planner/phase.hpp"
#include "milstol/planner.hpp"

namespace milstol::detail {

inline constexpr size_t limit_count = static_cast<size_t>(BindingConstraint::decision_speed) + 1;

struct Verdict {
  Reading reading;
  std::optional<BindingConstraint> failure;  // empty when the weight fits
  bool steppable = false;  // the failure's excess is a number the secant can step on
  // The excess over each limit (<= 0 within it), by BindingConstraint.
  std::array<double, limit_count> excesses{};
  std::array<bool, limit_count> judged{};  // the limits that apply to this run
  // The least room the distance limits leave (available - required), ft.
  double slack_ft = std::numeric_limits<double>::infinity();

  double excess(BindingConstraint limit) const { return excesses[static_cast<size_t>(limit)]; }
  void set(BindingConstraint limit, double excess_value, bool distance) {
    excesses[static_cast<size_t>(limit)] = excess_value;
    judged[static_cast<size_t>(limit)] = true;
    if (distance) slack_ft = std::min(slack_ft, -excess_value);
  }
  // The failure is the distance limit exceeded most, else `climb` when exceeded.
  void decide(std::initializer_list<BindingConstraint> distances, std::optional<BindingConstraint> climb) {
    for (BindingConstraint d : distances)
      if (excess(d) > 0.0 && (!failure || excess(d) > excess(*failure))) failure = d;
    if (!failure && climb && excess(*climb) > 0.0) failure = climb;
    steppable = failure.has_value();
  }
};

inline bool crosswind_exceeded(const std::optional<RunwayReport>& runway) {
  return runway && runway->crosswind_within_limit && !*runway->crosswind_within_limit;
}

// What fails a run before its limits are judged: a crosswind beyond the
// aircraft's limit, then a run that did not solve (`unsolved` binds then).
// Without a failure the caller judges the limits.
inline Verdict first_verdict(const Reading& reading, const std::optional<RunwayReport>& runway,
                             BindingConstraint unsolved) {
  Verdict v{reading, std::nullopt};
  if (crosswind_exceeded(runway)) v.failure = BindingConstraint::crosswind;
  else if (!v.reading.solved) v.failure = unsolved;
  return v;
}

// The distance a takeoff's field length is held against, and what it is called.
struct Available {
  double distance_ft = 0;
  BindingConstraint name = BindingConstraint::field_length;
};

inline Available takeoff_available(const WeightLimitQuery& q) {
  if (q.distance_available_ft > 0.0) return {q.distance_available_ft, BindingConstraint::field_length};
  return {*q.conditions.runway->distances.takeoff_run_available_ft, BindingConstraint::takeoff_run_available};
}

inline Available landing_available(const WeightLimitQuery& q) {
  if (q.distance_available_ft > 0.0) return {q.distance_available_ft, BindingConstraint::field_length};
  return {*q.conditions.runway->distances.landing_distance_available_ft,
          BindingConstraint::landing_distance_available};
}

inline Verdict judge(const TakeoffResult& r, const WeightLimitQuery& q) {
  Verdict v = first_verdict(read(r), r.runway,
                            r.status == TakeoffStatus::screen_not_reached ? BindingConstraint::climb_gradient
                                                                          : BindingConstraint::solver_status);
  if (v.failure) return v;
  if (r.far25 && r.far25->declared_fit) {
    const Far25Takeoff::DeclaredFit& fit = *r.far25->declared_fit;
    v.set(BindingConstraint::takeoff_run_available, fit.takeoff_run_excess_ft, true);
    v.set(BindingConstraint::takeoff_distance_available, fit.takeoff_distance_excess_ft, true);
    v.set(BindingConstraint::accelerate_stop_distance_available, fit.accelerate_stop_excess_ft, true);
  }
  const Available field = takeoff_available(q);
  const bool declared = r.far25 && r.far25->declared_fit;
  if (!declared) v.set(field.name, v.reading.distance_ft - field.distance_ft, true);
  std::optional<BindingConstraint> climb;
  if (r.far25) {
    const ClimbGradientCheck& g = r.far25->second_segment;
    v.set(BindingConstraint::climb_gradient, g.required_percent - g.gradient_percent, false);
    climb = BindingConstraint::climb_gradient;
  } else if (q.min_climb_rate_fpm && v.reading.climb_rate_fpm) {
    v.set(BindingConstraint::climb_rate, *q.min_climb_rate_fpm - *v.reading.climb_rate_fpm, false);
    climb = BindingConstraint::climb_rate;
  }
  if (declared)
    v.decide({BindingConstraint::takeoff_run_available, BindingConstraint::takeoff_distance_available,
              BindingConstraint::accelerate_stop_distance_available},
             climb);
  else
    v.decide({field.name}, climb);
  return v;
}

inline Verdict judge(const LandingResult& r, const WeightLimitQuery& q) {
  Verdict v = first_verdict(read(r), r.runway, BindingConstraint::solver_status);
  if (v.failure) return v;
  const Available field = landing_available(q);
  const double required_ft = r.far25 ? r.far25->required_landing_distance_ft : v.reading.distance_ft;
  v.set(field.name, required_ft - field.distance_ft, true);
  v.decide({field.name}, std::nullopt);
  return v;
}

// The limits within 1 ft of binding at the fitting weight, after `first`.
inline std::vector<BindingConstraint> binding_limits(BindingConstraint first, const Verdict& fit) {
  std::vector<BindingConstraint> out = {first};
  for (size_t i = 0; i < limit_count; ++i) {
    const auto limit = static_cast<BindingConstraint>(i);
    const bool distance = limit == BindingConstraint::field_length || limit == BindingConstraint::takeoff_run_available ||
                          limit == BindingConstraint::takeoff_distance_available ||
                          limit == BindingConstraint::accelerate_stop_distance_available ||
                          limit == BindingConstraint::landing_distance_available;
    if (distance && limit != first && fit.judged[i] && fit.excess(limit) > -1.0) out.push_back(limit);
  }
  return out;
}

}  // namespace milstol::detail
