#include "takeoff_segments.hpp"

#include <algorithm>
#include <cmath>

#include "equations_of_motion.hpp"
#include "milstol/constants.hpp"

namespace milstol::detail {
namespace {

using constants::degrees_per_radian;
using constants::knots_per_fps;
using constants::radians_per_degree;

// Fixed steps of the faithful mode, the listing's where it has one.
constexpr double ground_step_s = 1.0;    // as its ground run to V1
constexpr double stop_step_s = 0.5;      // as its abort
constexpr double rotation_step_s = 0.2;  // as its rotation
constexpr double climb_step_s = 0.2;
// Caps on our segments, in seconds of the segment.
constexpr double max_rotation_s = 60.0;
constexpr double max_climb_s = 120.0;
constexpr double climb_check_s = 2.0;     // how often the climb looks for a sink back
constexpr double sink_back_ft = -1.0;     // below the runway by this much: it did not fly

}  // namespace

TakeoffSegments::TakeoffSegments(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                                 const SolveOptions& options)
    : PhaseRun(aircraft, aircraft.definition().takeoff_limits, rules.flap_deg, env, options,
               "a tailwind makes the airspeed negative at the start of the run; the 1973 equations "
               "treat it as positive there"),
      rules_(rules) {}

void TakeoffSegments::set_engines(Engines engines) {
  engines_ = engines;
  const double count = model_.aircraft.definition().propulsion.engine_count;
  s_.engines_operating = engines == Engines::all ? count : count - 1.0;
  s_.engine_mode = engines == Engines::all ? 0 : 2;
}

void TakeoffSegments::start_from_rest(Engines engines) {
  set_engines(engines);
  at_runway();
  s_.time_s = s_.xe_ft = s_.ze_ft = 0.0;
  s_.theta_rad = 0.0;
  s_.throttle = 1.0;
  s_.friction = rules_.rolling_friction;
  s_.wet_braking = false;
  s_.dumpers_on = false;
  s_.reverse_on = false;
  s_.xe_dot = s_.headwind_fps;
  s_.ze_dot = 0.0;
  s_.pitch_rate_rps = 0.0;
}

void TakeoffSegments::begin(Integrate variables, double step_s) {
  s_.integrate = variables;
  s_.step_s = step_s;
  s_.gill_pass = 1;
  log_.start_segment();
}

bool TakeoffSegments::accelerate_to(double airspeed_fps, int segment_number) {
  begin(Integrate::speed_distance, ground_step_s);
  s_.pitch_rate_rps = 0.0;
  if (integrate_until({Event::Kind::airspeed_rises_to, airspeed_fps}, no_time_limit(), segment_number) ==
      Advance::event)
    return true;
  fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT",
       "the run along the runway never reached " + format_fixed(airspeed_fps * knots_per_fps, 2) + " KTS");
  return false;
}

bool TakeoffSegments::stop(const StopProcedure& p, FlightState* at_brakes) {
  begin(Integrate::speed_distance, stop_step_s);
  s_.pitch_rate_rps = 0.0;
  s_.theta_rad = 0.0;
  s_.ze_dot = 0.0;
  const Event rest{Event::Kind::ground_speed_falls_to_zero};
  const double idle_at_s = s_.time_s + p.reaction_time_s;
  const double brakes_at_s = idle_at_s + p.braking_delay_s;
  Advance a = integrate_until(rest, idle_at_s, segment::stop);
  if (a == Advance::time_limit) {
    s_.throttle = 0.0;
    a = integrate_until(rest, brakes_at_s, segment::stop);
  }
  if (a == Advance::time_limit) {
    s_.friction = model_.braking.coefficient;
    s_.wet_braking = model_.braking.wet_curve;
    s_.dumpers_on = true;
    if (p.reverse_thrust) {
      s_.reverse_on = true;
      const bool reverses = model_.aircraft.definition().propulsion.reverse_mode != ReverseMode::none;
      s_.engine_mode = engines_ == Engines::one_out ? 2 : (reverses ? 1 : 0);
    }
    if (at_brakes) *at_brakes = s_;
    a = integrate_until(rest, no_time_limit(), segment::stop);
  }
  if (a == Advance::event) return true;
  fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the stop never came to rest");
  return false;
}

bool TakeoffSegments::rotate_to_liftoff() {
  begin(Integrate::with_attitude, rotation_step_s);
  s_.ze_ft = s_.ze_dot = 0.0;
  const double rate_rps = rules_.rotation_rate_dps * radians_per_degree;
  const double max_attitude_rad = model_.ground_contact_alpha_rad - model_.wing_incidence_rad;
  const double give_up_s = s_.time_s + max_rotation_s;
  const Event liftoff{Event::Kind::normal_load_vanishes};
  Advance a = Advance::time_limit;
  if (s_.theta_rad < max_attitude_rad) {
    s_.pitch_rate_rps = rate_rps;
    a = integrate_until(liftoff, s_.time_s + (max_attitude_rad - s_.theta_rad) / rate_rps, segment::rotation);
  }
  if (a == Advance::time_limit) {
    s_.pitch_rate_rps = 0.0;  // the tail at the ground: the attitude is held
    a = integrate_until(liftoff, give_up_s, segment::rotation);
  }
  if (a == Advance::event) return true;
  fail(TakeoffStatus::liftoff_speed_not_found, "LIFTOFF_NOT_REACHED",
       a == Advance::time_limit ? "from VR the rotation did not lift the aircraft off within 60 s "
                                  "(the nose up, it stops accelerating): give a higher rotation speed"
                                : "the rotation segment did not end");
  return false;
}

double TakeoffSegments::climb_attitude_rad() {
  const double highest_rad = model_.max_alpha_rad - model_.wing_incidence_rad;
  double attitude_rad;
  if (rules_.climb_attitude_deg) {
    attitude_rad = *rules_.climb_attitude_deg * radians_per_degree - model_.slope_rad;
  } else {
    const FlightState steady = steady_climb(std::hypot(s_.xe_dot, s_.ze_dot));
    const double horizon_rad = steady.alpha_rad - model_.wing_incidence_rad + steady.gamma_rad;
    const bool usable = !steady.trim_singular && std::isfinite(horizon_rad);
    attitude_rad = usable ? horizon_rad - model_.slope_rad : s_.theta_rad;
    attitude_rad = std::min(attitude_rad, highest_rad);
  }
  return std::max(attitude_rad, s_.theta_rad);
}

FlightState TakeoffSegments::steady_climb(double airspeed_fps) const {
  FlightState steady = s_;
  steady.airspeed_fps = airspeed_fps;
  steady.alpha_rad = model_.wing_incidence_rad + s_.theta_rad;
  steady.gamma_rad = 0.0;
  steady.gn = 1.0;
  steady.gt = 0.0;
  steady.reverse_on = steady.dumpers_on = false;
  steady.qs_lb = half_rho_s(model_, steady) * airspeed_fps * airspeed_fps;
  equations_of_motion(model_, steady, EomMode::solve_alpha_gamma);
  return steady;
}

ScreenPoint TakeoffSegments::point_here() const {
  ScreenPoint p;
  p.height_ft = s_.ze_ft;
  p.distance_ft = s_.xe_ft;
  p.time_s = s_.time_s;
  p.airspeed_kt = std::hypot(s_.xe_dot, s_.ze_dot) * knots_per_fps;
  p.climb_gradient_percent = 100.0 * std::tan(std::atan2(s_.ze_dot, s_.xe_dot) + model_.slope_rad);
  return p;
}

bool TakeoffSegments::climb_to(const std::vector<double>& heights_ft, double attitude_rad,
                               std::vector<ScreenPoint>& crossings) {
  begin(Integrate::with_height, climb_step_s);
  s_.ze_ft = s_.ze_dot = 0.0;
  const double rate_rps = rules_.rotation_rate_dps * radians_per_degree;
  const double liftoff_s = s_.time_s;
  bool pitching = attitude_rad > s_.theta_rad;
  const double hold_at_s = pitching ? s_.time_s + (attitude_rad - s_.theta_rad) / rate_rps : s_.time_s;
  s_.pitch_rate_rps = pitching ? rate_rps : 0.0;
  for (double height_ft : heights_ft) {
    const Event screen{Event::Kind::height_rises_to, 0.0, height_ft};
    for (;;) {
      const double check_at_s = s_.time_s + climb_check_s;
      const Advance a = integrate_until(screen, pitching ? std::min(hold_at_s, check_at_s) : check_at_s,
                                        segment::climb);
      if (a == Advance::event) break;
      if (a != Advance::time_limit) {
        fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the climb to the screen height did not end");
        return false;
      }
      if (pitching && s_.time_s >= hold_at_s) {
        pitching = false;
        s_.pitch_rate_rps = 0.0;
      }
      if (s_.ze_ft < sink_back_ft || s_.time_s - liftoff_s > max_climb_s) {
        log_.warn_once("SCREEN_NOT_REACHED", Severity::warning,
                  "the climb did not reach " + format_fixed(height_ft, 1) + " FT (" +
                      (s_.ze_ft < sink_back_ft ? "it sank back to the runway" : "not within 120 s") + ")");
        return false;
      }
    }
    crossings.push_back(point_here());
  }
  return true;
}

bool TakeoffSegments::climb_path(double screen_ft, bool with_35_ft, TakeoffPath& path) {
  path.liftoff_speed_kt = std::hypot(s_.xe_dot, s_.ze_dot) * knots_per_fps;
  path.liftoff_distance_ft = s_.xe_ft;
  path.liftoff_time_s = s_.time_s;
  const double attitude_rad = climb_attitude_rad();
  path.climb_attitude_deg = (attitude_rad + model_.slope_rad) * degrees_per_radian;
  std::vector<double> heights = {screen_ft};
  const bool add_35 = with_35_ft && screen_ft < 35.0;
  if (add_35) heights.push_back(35.0);
  std::vector<ScreenPoint> crossings;
  path.reached_screen = climb_to(heights, attitude_rad, crossings);
  if (!crossings.empty()) path.screen = crossings.front();
  if (add_35 && crossings.size() == 2) path.at_35_ft = crossings.back();
  return path.reached_screen;
}

bool TakeoffSegments::all_engines_path(double vr_fps, double screen_ft, TakeoffPath& path) {
  path.engine_out = false;
  path.vr_kt = vr_fps * knots_per_fps;
  start_from_rest(Engines::all);
  if (!accelerate_to(vr_fps, segment::ground_run)) return false;
  if (!rotate_to_liftoff()) return false;
  return climb_path(screen_ft, false, path);
}

}  // namespace milstol::detail
