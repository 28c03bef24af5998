#pragma once
// What the analyses need of a phase, as overloads on its rules and result
// types, so that each analysis is written once for the takeoff and the
// landing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "milstol/solver.hpp"

namespace milstol::detail {

inline TakeoffResult solve(const Aircraft& aircraft, const Conditions& conditions, const TakeoffRules& rules,
                           const SolveOptions& options) {
  return solve_takeoff(aircraft, conditions, rules, options);
}
inline LandingResult solve(const Aircraft& aircraft, const Conditions& conditions, const LandingRules& rules,
                           const SolveOptions& options) {
  return solve_landing(aircraft, conditions, rules, options);
}

// A run's figures as the analyses use them.
struct Reading {
  bool solved = false;    // takeoff balanced (or at VMCG), landing ok
  bool deadline = false;  // ended by the compute deadline
  double distance_ft = 0;  // balanced field length, or total landing distance
  std::optional<double> climb_rate_fpm;  // engine-out at liftoff (takeoff only)
  const char* status = "";
};

inline Reading read(const TakeoffResult& r) {
  return {r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg,
          r.status == TakeoffStatus::deadline_exceeded, r.balanced_field_length_ft, r.climb_rate_at_liftoff_fpm,
          to_string(r.status)};
}
inline Reading read(const LandingResult& r) {
  return {r.status == LandingStatus::ok, r.status == LandingStatus::deadline_exceeded, r.total_distance_ft,
          std::nullopt, to_string(r.status)};
}

// The liftoff and approach speeds rise in 1% steps: factors this far apart
// took a different number of raises.
inline constexpr double speed_raise_gap = 0.005;

inline std::string fixed3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

// How a speed factor moves from the lower run to the upper one: "a 1% raise
// of the liftoff speed", "2 1% raises ...", "a 1% lowering ..." (a change that
// is not whole percents, as the VR correction makes, gives the factors).
inline std::string speed_change(double lower, double upper, const char* speed) {
  const double d = upper - lower;
  const long n = std::lround(std::abs(d) * 100.0);
  const char* way = d > 0 ? "raise" : "lowering";
  if (n >= 1 && std::abs(std::abs(d) - n / 100.0) < 0.001)
    return (n == 1 ? std::string("a 1% ") + way : std::to_string(n) + " 1% " + way + "s") + " of the " + speed;
  return std::string("a ") + way + " of the " + speed + " (factor " + fixed3(lower) + " to " + fixed3(upper) + ")";
}

// The discrete choice the run at the lower value `a` and the one at the
// upper value `b` differ in, worded from `a` to `b` ("" when none): a
// difference across it measures a jump, not a slope.
inline std::string discrete_change(const TakeoffResult& a, const TakeoffResult& b) {
  if (a.status != b.status)
    return std::string("a change of status from ") + to_string(a.status) + " to " + to_string(b.status);
  // far-25 has no speed raises (its VR is given or continuous, its liftoff
  // found by integration) and its V1 search counts trials, not a balance:
  // what changes discretely is where V1 comes to rest.
  if (a.far25 && b.far25) {
    if (a.far25->v1_bound != b.far25->v1_bound)
      return std::string("a change of the V1 bound from ") + to_string(a.far25->v1_bound) + " to " +
             to_string(b.far25->v1_bound);
    return "";
  }
  if (a.liftoff_speed_set_by_stall != b.liftoff_speed_set_by_stall)
    return a.liftoff_speed_set_by_stall ? "a switch of the liftoff speed from the stall speed to VMCA"
                                        : "a switch of the liftoff speed from VMCA to the stall speed";
  if (std::abs(a.liftoff_speed_factor - b.liftoff_speed_factor) >= speed_raise_gap)
    return speed_change(a.liftoff_speed_factor, b.liftoff_speed_factor, "liftoff speed");
  if (std::abs(a.balance_iterations - b.balance_iterations) > 1)
    return "a change of the balance iterations from " + std::to_string(a.balance_iterations) + " to " +
           std::to_string(b.balance_iterations);
  return "";
}

inline bool glide_slope_reset(const LandingResult& r) {
  return std::any_of(r.warnings.begin(), r.warnings.end(), [](const Warning& w) { return w.code == "GAMMA_RESET"; });
}

inline std::string discrete_change(const LandingResult& a, const LandingResult& b) {
  if (a.status != b.status)
    return std::string("a change of status from ") + to_string(a.status) + " to " + to_string(b.status);
  if (std::abs(a.approach_speed_factor - b.approach_speed_factor) >= speed_raise_gap)
    return speed_change(a.approach_speed_factor, b.approach_speed_factor, "approach speed");
  if (glide_slope_reset(a) != glide_slope_reset(b))
    return glide_slope_reset(b) ? "the onset of the glide slope reset" : "the end of the glide slope reset";
  return "";
}

}  // namespace milstol::detail
