#pragma once
// What the analyses need of a phase, as overloads on its rules and result
// types, so that each analysis is written once for the takeoff and the
// landing.
#include <algorithm>
#include <cmath>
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

// The discrete choice two runs differ in ("" when none): a difference across
// it measures a jump, not a slope.
inline std::string discrete_change(const TakeoffResult& a, const TakeoffResult& b) {
  if (a.status != b.status)
    return std::string("status ") + to_string(a.status) + " vs " + to_string(b.status);
  if (a.liftoff_speed_set_by_stall != b.liftoff_speed_set_by_stall)
    return "liftoff speed set by the stall speed on one side, by VMCA on the other";
  if (std::abs(a.liftoff_speed_factor - b.liftoff_speed_factor) >= speed_raise_gap)
    return "liftoff speed factor " + std::to_string(a.liftoff_speed_factor) + " vs " +
           std::to_string(b.liftoff_speed_factor);
  if (std::abs(a.balance_iterations - b.balance_iterations) > 1)
    return "balance iterations " + std::to_string(a.balance_iterations) + " vs " +
           std::to_string(b.balance_iterations);
  return "";
}

inline bool glide_slope_reset(const LandingResult& r) {
  return std::any_of(r.warnings.begin(), r.warnings.end(), [](const Warning& w) { return w.code == "GAMMA_RESET"; });
}

inline std::string discrete_change(const LandingResult& a, const LandingResult& b) {
  if (a.status != b.status)
    return std::string("status ") + to_string(a.status) + " vs " + to_string(b.status);
  if (std::abs(a.approach_speed_factor - b.approach_speed_factor) >= speed_raise_gap)
    return "approach speed factor " + std::to_string(a.approach_speed_factor) + " vs " +
           std::to_string(b.approach_speed_factor);
  if (glide_slope_reset(a) != glide_slope_reset(b)) return "glide slope reset on one side only";
  return "";
}

}  // namespace milstol::detail
