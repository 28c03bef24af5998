#include "told/told_runs.hpp"

#include <algorithm>

#include "milstol/constants.hpp"
#include "told/brake_energy.hpp"

namespace milstol::detail {

ToldRuns::ToldRuns(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                   const SolveOptions& options)
    : TakeoffSegments(aircraft, env, rules, options) {}

double ToldRuns::start_airspeed_fps() const { return std::max(0.0, s_.headwind_fps); }

std::optional<Reach> ToldRuns::reach(double airspeed_fps) {
  if (failed_) return std::nullopt;
  start_from_rest(Engines::all);
  if (!accelerate_to(airspeed_fps, segment::ground_run)) return std::nullopt;
  return Reach{s_.xe_ft, s_.time_s};
}

std::optional<Abort> ToldRuns::abort_from(double airspeed_fps) {
  const std::optional<Reach> at = reach(airspeed_fps);
  if (!at) return std::nullopt;
  // The 1973 abort: the critical engine fails at the abort speed; its
  // thrust held for the reaction time, then idle; after the braking delay
  // brakes, lift dumpers and symmetric reverse thrust.
  set_engines(Engines::one_out);
  FlightState braked;  // at rest unless the brakes come on
  if (!stop({rules_.reaction_time_s, rules_.braking_delay_s, true}, &braked)) return std::nullopt;
  const BrakeWork work = brake_work(model_, braked, rules_.rolling_friction);
  s_.equation_evaluations += work.evaluations;
  if (!work.stops) {
    fail(TakeoffStatus::integration_limit, "BRAKED_STOP_NOT_DECELERATING",
         "with the brakes on the aircraft does not decelerate at every speed: no brake energy");
    return std::nullopt;
  }
  return Abort{s_.xe_ft, s_.time_s - at->time_s, work.energy_ft_lb};
}

std::optional<TakeoffPath> ToldRuns::go_from(double airspeed_fps, double vr_fps, std::optional<double> screen_ft) {
  const std::optional<Reach> at = reach(airspeed_fps);
  if (!at) return std::nullopt;
  TakeoffPath path;
  path.v1_kt = airspeed_fps * constants::knots_per_fps;
  path.vr_kt = vr_fps * constants::knots_per_fps;
  set_engines(Engines::one_out);
  if (airspeed_fps < vr_fps && !accelerate_to(vr_fps, segment::engine_out_run)) return std::nullopt;
  if (!rotate_to_liftoff()) return std::nullopt;
  if (screen_ft) {
    climb_path(*screen_ft, false, path);
    if (failed_) return std::nullopt;
  } else {
    path.liftoff_speed_kt = s_.xe_dot * constants::knots_per_fps;
    path.liftoff_distance_ft = s_.xe_ft;
    path.liftoff_time_s = s_.time_s;
  }
  return path;
}

std::optional<TakeoffPath> ToldRuns::all_engines(double vr_fps, double screen_ft) {
  if (failed_) return std::nullopt;
  TakeoffPath path;
  all_engines_path(vr_fps, screen_ft, path);
  if (failed_) return std::nullopt;
  return path;
}

}  // namespace milstol::detail
