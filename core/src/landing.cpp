// LANDING: the no-flare landing of section 2.2.2, steps 1-6, following the
// listing's labels (given in the comments) and its step sizes.
#include <algorithm>
#include <cmath>
#include <vector>

#include "equations_of_motion.hpp"
#include "milstol/constants.hpp"
#include "landing_run.hpp"
#include "stall_speed.hpp"

namespace milstol {
namespace detail {
namespace {

using constants::degrees_per_radian;
using constants::fps_per_knot;
using constants::knots_per_fps;
using constants::radians_per_degree;

constexpr double rollout_step_s = 0.2;   // touchdown to nosedown, nosedown to stop
constexpr double stall_height_ft = 50.0;  // LANDING computes the stall speed 50 ft up
constexpr int max_glide_slope_resets = 20;

}  // namespace

// The output block's throttle checks. The listing's test is always true-skipped
// (ISEG.NE.1 .OR. ISEG.NE.3 ...), so the 1973 program never printed these.
void LandingRun::report_throttle(int segment) {
  if (s_.throttle > 1.0)
    log_.warn("THROTTLE_ABOVE_MAX", Severity::warning,
              "THROTTLE GREATER THAN MAXIMUM POWER (segment " + std::to_string(segment) + ", throttle " +
                  format_fixed(s_.throttle, 3) + ")");
  else if (s_.throttle < 0.0)
    log_.warn("THROTTLE_BELOW_IDLE", Severity::warning,
              "THROTTLE LESS THAN IDLE POWER (segment " + std::to_string(segment) + ", throttle " +
                  format_fixed(s_.throttle, 3) + ")");
}

// 50-65 and the margins: VAP = max(APR*VMCA, APR*VMCG, APR*VS,
// VS*sqrt(1+DGTH), VS*sqrt(1+DGTD)), VS the engine-out power-on stall speed.
void LandingRun::approach_speed() {
  set_altitude(model_, s_, runway_ft_ + model_.quarter_chord_height_ft + stall_height_ft);
  s_.throttle = 1.0;
  const StallSpeed stall = engine_out_stall_speed(model_, s_, {false, 15});
  out_.stall_iterations = stall.iterations;
  if (!stall.converged)
    log_.warn("STALL_SPEED_NOT_CONVERGED", Severity::warning,
              "the power-on stall speed iteration stopped after 15 steps");
  s_.engines_operating += 1.0;
  s_.engine_mode = 0;
  const double vsf = s_.stall_speed_fps;
  const double apr = rules_.approach_speed_ratio;
  double vap = rules_.vmca_kt * fps_per_knot * apr;
  vap = std::max(vap, rules_.vmcg_kt * fps_per_knot * apr);
  vap = std::max(vap, vsf * apr);
  vap = std::max(vap, vsf * std::sqrt(1.0 + rules_.obstacle_load_factor_increment));
  vap = std::max(vap, vsf * std::sqrt(1.0 + rules_.touchdown_load_factor_increment));
  approach_fps_ = vap;
  approach_factor_ = vap / vsf;
}

// 105: one percent of the stall speed more.
void LandingRun::raise_approach_speed() {
  ++raises_;
  const double factor = approach_factor_ + raises_ / 100.0;
  approach_fps_ = s_.stall_speed_fps * factor;
  log_.warn("VAP_INCREASED", Severity::info, "VAP INCREASED TO " + format_fixed(factor, 3) + " TIMES VSTALL");
}

double LandingRun::climb_available(int segment) {
  s_.throttle = 1.0;
  s_.engines_operating -= 1.0;
  s_.engine_mode = 2;
  equations_of_motion(model_, s_, EomMode::solve_alpha_gamma);
  s_.engines_operating += 1.0;
  s_.engine_mode = 0;
  s_.theta_rad = s_.alpha_rad - model_.wing_incidence_rad + s_.gamma_rad;
  log_.row(model_, s_, segment);
  return 60.0 * s_.airspeed_fps * std::sin(s_.gamma_rad);
}

// 100-120: trim at touchdown; raise VAP for the alpha and tail limits, reduce
// the glide slope for the sink-rate limit, check for nosewheel first.
Next LandingRun::touchdown() {
  for (;;) {
    if (log_.past_deadline()) {
      fail(LandingStatus::deadline_exceeded, "DEADLINE_EXCEEDED", "the compute deadline passed");
      return Next::stop;
    }
    s_.airspeed_fps = approach_fps_;
    s_.time_s = s_.xe_ft = s_.ze_ft = 0.0;
    s_.pitch_rate_rps = 0.0;
    const double glide_slope_rad = rules_.glide_slope_deg * radians_per_degree;
    if (gamma_resets_ == 0 || s_.gamma_rad < glide_slope_rad) s_.gamma_rad = glide_slope_rad;
    at_height(0.0);
    trim_glide();
    if (!check_trim("touchdown")) return Next::stop;
    s_.theta_rad = s_.alpha_rad + s_.gamma_rad - model_.wing_incidence_rad;
    const bool raise = s_.alpha_rad > model_.max_alpha_rad;
    if (!raise && s_.airspeed_fps * std::sin(s_.gamma_rad) < -(rules_.max_sink_rate_fps * 1.01)) {
      s_.gamma_rad = std::asin(-rules_.max_sink_rate_fps / s_.airspeed_fps);
      if (++gamma_resets_ > max_glide_slope_resets) break;
      log_.warn("GAMMA_RESET", Severity::info,
                "MAXIMUM RATE-OF-SINK EXCEEDED. GAMMA RESET TO " +
                    format_fixed(s_.gamma_rad * degrees_per_radian, 3) + " DEG");
      continue;
    }
    if (raise || s_.theta_rad > model_.ground_contact_alpha_rad - model_.wing_incidence_rad) {
      if (raises_ >= log_.limits().max_approach_speed_raises) {
        fail(LandingStatus::approach_speed_not_found, "APPROACH_SPEED_NOT_FOUND",
             "the touchdown alpha or attitude stays above its limit after " +
                 std::to_string(raises_) + " raises of VAP");
        return Next::stop;
      }
      raise_approach_speed();
      continue;
    }
    if (s_.theta_rad >= -0.001) {
      touchdown_gamma_rad_ = s_.gamma_rad;
      log_.row(model_, s_, 1);
      report_throttle(1);
      out_.touchdown_alpha_deg = s_.alpha_rad * degrees_per_radian;
      out_.touchdown_theta_deg = s_.theta_rad * degrees_per_radian;
      out_.touchdown_sink_rate_fpm = 60.0 * s_.airspeed_fps * std::sin(s_.gamma_rad);
      out_.touchdown_throttle = s_.throttle;
      return Next::go_on;
    }
    // Nose low: steepen the path until the attitude is zero.
    s_.gamma_rad = model_.wing_incidence_rad - s_.alpha_rad;
    if (++gamma_resets_ > max_glide_slope_resets) break;
    if (s_.gamma_rad < 0.0 && s_.airspeed_fps * std::sin(s_.gamma_rad) >= -rules_.max_sink_rate_fps) continue;
    fail(LandingStatus::gamma_not_negative, "GAMMA_NOT_NEGATIVE", "GAMMA IS GT. OR EQ. TO ZERO - RETURN");
    return Next::stop;
  }
  fail(LandingStatus::nosewheel_first, "NOSEWHEEL_FIRST",
       "THETA IS LT. ZERO - CONFIGURATION LANDS NOSEWHEEL FIRST - RETURN (ALPHA = " +
           format_fixed(s_.alpha_rad * degrees_per_radian, 3) +
           " DEG, GAMMA = " + format_fixed(s_.gamma_rad * degrees_per_radian, 3) +
           " DEG, THETA = " + format_fixed(s_.theta_rad * degrees_per_radian, 3) + " DEG)");
  return Next::stop;
}

// 150-175: the same approach speed and glide slope at the obstacle height.
Next LandingRun::obstacle() {
  s_.ze_ft = rules_.obstacle_height_ft;
  s_.gamma_rad = touchdown_gamma_rad_;
  at_height(rules_.obstacle_height_ft);
  trim_glide();
  if (!check_trim("the obstacle")) return Next::stop;
  s_.theta_rad = s_.alpha_rad + s_.gamma_rad - model_.wing_incidence_rad;
  if (s_.alpha_rad > model_.max_alpha_rad) {
    if (raises_ >= log_.limits().max_approach_speed_raises) {
      fail(LandingStatus::approach_speed_not_found, "APPROACH_SPEED_NOT_FOUND",
           "the obstacle alpha stays above its limit");
      return Next::stop;
    }
    raise_approach_speed();
    return Next::retry;
  }
  log_.row(model_, s_, 3);
  report_throttle(3);
  out_.obstacle_alpha_deg = s_.alpha_rad * degrees_per_radian;
  out_.climb_rate_available_obstacle_fpm = climb_available(4);
  return check_trim("the obstacle climb") ? Next::go_on : Next::stop;
}

// 200: obstacle to touchdown in one step along the straight glide path.
Next LandingRun::air_distance() {
  s_.gamma_rad = touchdown_gamma_rad_;
  if (s_.gamma_rad >= 0.0) {
    fail(LandingStatus::gamma_not_negative, "GAMMA_NOT_NEGATIVE", "GAMMA IS GT. OR EQ. TO ZERO - RETURN");
    return Next::stop;
  }
  if (s_.theta_rad < -0.001) {
    fail(LandingStatus::nosewheel_first, "NOSEWHEEL_FIRST",
         "THETA IS LT. ZERO - CONFIGURATION LANDS NOSEWHEEL FIRST - RETURN");
    return Next::stop;
  }
  // On a sloped runway the glide closes on the surface at gamma - slope.
  const double to_runway_rad = model_.sloped ? s_.gamma_rad - model_.slope_rad : s_.gamma_rad;
  if (to_runway_rad >= 0.0) {
    fail(LandingStatus::gamma_not_negative, "GAMMA_NOT_NEGATIVE",
         "the glide is not steeper than the downhill runway: it never reaches the surface");
    return Next::stop;
  }
  air_time_s_ = rules_.obstacle_height_ft / (approach_fps_ * std::sin(std::abs(to_runway_rad)));
  air_distance_ft_ = air_time_s_ * approach_fps_ * std::cos(to_runway_rad);
  s_.time_s = air_time_s_;
  s_.xe_ft = air_distance_ft_;
  s_.ze_ft = 0.0;
  at_height(0.0);
  trim_glide();
  if (!check_trim("touchdown after the air distance")) return Next::stop;
  s_.theta_rad = s_.alpha_rad - model_.wing_incidence_rad + s_.gamma_rad;
  log_.row(model_, s_, 5);
  report_throttle(5);
  return Next::go_on;
}

// 250-270: main wheels down, idle, rolling friction; the nose comes down at
// the rotation rate.
Next LandingRun::touchdown_to_nosedown() {
  s_.time_s = 0.0;
  s_.throttle = 0.0;
  s_.xe_ft = s_.ze_ft = 0.0;
  if (model_.sloped) {  // into the runway's frame: path and attitude measured from its surface
    s_.gamma_rad -= model_.slope_rad;
    s_.theta_rad -= model_.slope_rad;
    if (s_.theta_rad < -0.001) {
      fail(LandingStatus::nosewheel_first, "NOSEWHEEL_FIRST",
           "on this uphill runway the touchdown attitude is below the surface's: it lands nosewheel first");
      return Next::stop;
    }
  }
  s_.xe_dot = approach_fps_ * std::cos(s_.gamma_rad);
  s_.ze_dot = 0.0;
  s_.gamma_rad = 0.0;
  s_.alpha_rad = s_.theta_rad + model_.wing_incidence_rad;
  s_.integrate = Integrate::with_attitude;
  s_.pitch_rate_rps = -rules_.rotation_rate_dps * radians_per_degree;
  s_.friction = rules_.rolling_friction;
  s_.step_s = rollout_step_s;
  s_.gill_pass = 1;
  s_.airspeed_fps = s_.xe_dot;
  log_.start_segment();
  if (converged()) {
    if (advance({Event::Kind::attitude_falls_to_zero}, no_time_limit(), 6) != Advance::event) {
      fail(LandingStatus::integration_limit, "INTEGRATION_LIMIT", "the nose never came down");
      return Next::stop;
    }
    s_.alpha_rad = model_.wing_incidence_rad;
    return nose_down();
  }
  double previous_fps;
  do {
    previous_fps = s_.airspeed_fps;
    if (!step(6)) {
      fail(LandingStatus::integration_limit, "INTEGRATION_LIMIT", "the nose never came down");
      return Next::stop;
    }
  } while (s_.alpha_rad - model_.wing_incidence_rad > 0.0);
  if (s_.alpha_rad - model_.wing_incidence_rad < 0.0) {
    const double dt = (model_.wing_incidence_rad - s_.alpha_rad) / s_.pitch_rate_rps;  // < 0
    s_.alpha_rad = model_.wing_incidence_rad;
    // As listed: the speed is extrapolated with the sign of DT reversed.
    const double nosedown_fps = s_.airspeed_fps - (s_.airspeed_fps - previous_fps) / s_.step_s * dt;
    s_.xe_ft += (0.5 * (s_.airspeed_fps + nosedown_fps) - s_.headwind_fps) * dt;
    s_.airspeed_fps = nosedown_fps;
    s_.time_s += dt;
  }
  return nose_down();
}

Next LandingRun::nose_down() {
  nosedown_time_s_ = s_.time_s;
  nosedown_distance_ft_ = s_.xe_ft;
  out_.nosedown_speed_kt = s_.airspeed_fps * knots_per_fps;
  s_.qs_lb = half_rho_s(model_, s_) * s_.airspeed_fps * s_.airspeed_fps;
  equations_of_motion(model_, s_, EomMode::ground);
  s_.theta_rad = 0.0;
  log_.row(model_, s_, 7);
  return Next::go_on;
}

// 300-340: dumpers, brakes and reverse thrust after their delays from
// touchdown, to a stop.
Next LandingRun::nosedown_to_stop() {
  start_roll_to_stop(rollout_step_s, s_.airspeed_fps);
  if (converged()) return converged_nosedown_to_stop();
  const bool stopped = roll_to_stop(8, [&] {
    const double since_touchdown_s = s_.time_s + nosedown_time_s_;
    switch_rollout_aids([&](double delay_s) { return since_touchdown_s >= delay_s; });
  });
  if (!stopped) {
    fail(LandingStatus::integration_limit, "INTEGRATION_LIMIT", "the landing roll never stopped");
    return Next::stop;
  }
  return stopped_on_runway();
}

// The same roll with each aid switched at its exact time (segment time
// delay - nosedown time), the stop found by root finding.
Next LandingRun::converged_nosedown_to_stop() {
  const auto passed = [&](double delay_s) { return s_.time_s >= delay_s - nosedown_time_s_; };
  std::vector<double> switch_times_s;
  for (double delay_s : {rules_.dumper_delay_s, rules_.brake_delay_s, rules_.reverse_delay_s})
    if (!passed(delay_s)) switch_times_s.push_back(delay_s - nosedown_time_s_);
  std::sort(switch_times_s.begin(), switch_times_s.end());
  const Event stop{Event::Kind::ground_speed_falls_to_zero};
  switch_rollout_aids(passed);
  Advance a = Advance::time_limit;
  for (double at_s : switch_times_s) {
    if (at_s > s_.time_s) a = advance(stop, at_s, 8);
    if (a != Advance::time_limit) break;
    switch_rollout_aids(passed);
  }
  if (a == Advance::time_limit) a = advance(stop, no_time_limit(), 8);
  if (a != Advance::event) {
    fail(LandingStatus::integration_limit, "INTEGRATION_LIMIT", "the landing roll never stopped");
    return Next::stop;
  }
  return stopped_on_runway();
}

Next LandingRun::stopped_on_runway() {
  s_.airspeed_fps = s_.headwind_fps;
  s_.qs_lb = half_rho_s(model_, s_) * s_.airspeed_fps * s_.airspeed_fps;
  equations_of_motion(model_, s_, EomMode::ground);
  log_.row(model_, s_, 9);
  return Next::go_on;
}

// What is known of the approach, also when a run ends early.
void LandingRun::report_speeds() {
  out_.approach_speed_kt = approach_fps_ * knots_per_fps;
  out_.stall_speed_kt = s_.stall_speed_fps * knots_per_fps;
  out_.approach_speed_factor = s_.stall_speed_fps > 0.0 ? approach_fps_ / s_.stall_speed_fps : 0.0;
  out_.glide_slope_deg = touchdown_gamma_rad_ * degrees_per_radian;
}

// 350: the summary.
void LandingRun::summarize(double braking_ft, double braking_s) {
  report_speeds();
  out_.air_distance_ft = air_distance_ft_;
  out_.air_time_s = air_time_s_;
  out_.nosedown_distance_ft = nosedown_distance_ft_;
  out_.nosedown_time_s = nosedown_time_s_;
  out_.braking_distance_ft = braking_ft;
  out_.braking_time_s = braking_s;
  out_.ground_distance_ft = nosedown_distance_ft_ + braking_ft;
  out_.ground_time_s = nosedown_time_s_ + braking_s;
  out_.total_distance_ft = out_.ground_distance_ft + air_distance_ft_;
  out_.total_time_s = out_.ground_time_s + air_time_s_;
}

LandingResult LandingRun::run() {
  if (far25_) vsr0_fps_ = reference_stall_speed_fps(model_, s_);
  approach_speed();
  for (;;) {
    if (touchdown() == Next::stop) return stopped();
    out_.climb_rate_available_touchdown_fpm = climb_available(2);
    if (!check_trim("the touchdown climb")) return stopped();
    const Next next = obstacle();
    if (next == Next::stop) return stopped();
    if (next == Next::go_on) break;
  }
  if (far25_) {
    if (far25_air() == Next::stop) return stopped();
    if (far25_rollout() == Next::stop) return stopped();
    far25_summary();
    return finished();
  }
  if (air_distance() == Next::stop) return stopped();
  if (touchdown_to_nosedown() == Next::stop) return stopped();
  if (nosedown_to_stop() == Next::stop) return stopped();
  summarize(s_.xe_ft, s_.time_s);  // the roll from the nosedown starts at 0
  return finished();
}

}  // namespace detail

LandingResult solve_landing(const Aircraft& aircraft, const Conditions& conditions, const LandingRules& rules,
                            const SolveOptions& options) {
  validate(conditions);
  validate(rules);
  validate(options.accuracy);
  const detail::RunEnvironment env =
      detail::resolve_environment(aircraft, conditions, rules.standard, rules.wind_factors, rules.braking_friction);
  if (rules.standard == RuleSet::far_25) return detail::solve_far25_landing(aircraft, env, rules, options);
  return detail::LandingRun(aircraft, env, rules, options).run();
}

}  // namespace milstol
