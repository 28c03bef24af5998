// TAKEOFF: the balanced-field takeoff of section 2.2.1, steps 1-7, following
// the listing's labels (given in the comments) and its step sizes.
#include <cmath>

#include "equations_of_motion.hpp"
#include "far25_takeoff.hpp"
#include "milstol/constants.hpp"
#include "stall_speed.hpp"
#include "takeoff_segments.hpp"

namespace milstol {
namespace {

using namespace detail;
using constants::degrees_per_radian;
using constants::fps_per_knot;
using constants::knots_per_fps;
using constants::radians_per_degree;

constexpr double rotation_step_s = -0.2;      // VLO to VR, backwards
constexpr double acceleration_step_s = -0.2;  // VR to V1, backwards
constexpr double abort_step_s = 0.5;          // V1 to stop
constexpr double ground_run_step_s = 1.0;     // V = 0 to V1

enum class Next { go_on, retry, stop };

class TakeoffRun : TakeoffSegments {
 public:
  TakeoffRun(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& r, const SolveOptions& o)
      : TakeoffSegments(aircraft, env, r, o) {}

  TakeoffResult run();

 private:
  void condition_row(int segment) {
    s_.qs_lb = half_rho_s(model_, s_) * s_.airspeed_fps * s_.airspeed_fps;
    equations_of_motion(model_, s_, EomMode::ground);
    log_.row(model_, s_, segment);
  }

  void set_liftoff_speed();
  Next liftoff_alpha();
  void climb_at_liftoff();
  Next integrate_rotation();
  Next liftoff_to_rotation();
  Next finish_rotation();
  Next acceleration_vr_to_v1();
  Next abort_to_stop();
  Next converged_abort_to_stop();
  Next stopped_after_abort();
  void idle_after_reaction() { s_.throttle = 0.0; }
  void brake_after_delay() {
    s_.friction = model_.braking.coefficient;  // BCOEF, or the surface's
    s_.wet_braking = model_.braking.wet_curve;
    s_.reverse_on = true;
    s_.engine_mode = 2;
    s_.dumpers_on = true;
  }
  Next balance();
  Next ground_run_to_v1();
  Next reached_v1();
  void summarize();
  void report_speeds();
  TakeoffResult stopped() {
    report_speeds();
    return finished();
  }

  void screen_paths();

  double vmca_fps_ = 0, vmcg_fps_ = 0, v1_fps_ = 0, vlof_fps_ = 0, vr_fps_ = 0;
  double liftoff_alpha_rad_ = 0;  // ALFLO
  int raises_ = 0;                // IVSC
  bool stall_governs_ = false;    // ILOF
  int vr_corrections_ = 0;
  // Segment distances and times (SEG1 TIME1 ... SEG5 TIME5).
  double seg1_ = 0, time1_ = 0, seg2_ = 0, time2_ = 0, seg3_ = 0, time3_ = 0, seg5_ = 0, time5_ = 0;
  // The balancing iteration's memory (IBAL VOLD VNEW D1..D4).
  int ibal_ = 0;
  double v_old_ = 0, d1_ = 0, d2_ = 0;
  double rotation_back_s_ = 0;  // DT: from the last rotation step back to zero attitude
  struct RotationMemo {
    bool valid = false;
    double vlof_fps = 0, liftoff_alpha_rad = 0, vr_fps = 0, rotation_back_s = 0;
    FlightState state;
    std::vector<HistoryRow> rows;
  } memo_;
};

// 160-25: engine-out power-on stall speed, then VLOF = VSC * VMCA, or the
// stall speed times sqrt(1 + DGLO) when that is higher.
void TakeoffRun::set_liftoff_speed() {
  const StallSpeed stall = engine_out_stall_speed(model_, s_, {true, 10});
  out_.stall_iterations = stall.iterations;
  if (!stall.converged)
    log_.warn("STALL_SPEED_NOT_CONVERGED", Severity::warning,
              "the power-on stall speed iteration stopped after 10 steps");
  const double vsf = s_.stall_speed_fps;
  vlof_fps_ = rules_.liftoff_speed_ratio * vmca_fps_;
  const double stall_floor = vsf * std::sqrt(1.0 + rules_.liftoff_load_factor_increment);
  if (vlof_fps_ < stall_floor) {
    stall_governs_ = true;
    vlof_fps_ = stall_floor;
  }
}

// 190-211: liftoff alpha with an engine out; raise VLO by 1% until the alpha
// is within the ground-contact angle.
Next TakeoffRun::liftoff_alpha() {
  for (;;) {
    s_.airspeed_fps = vlof_fps_;
    s_.throttle = 1.0;
    s_.dumpers_on = false;
    s_.reverse_on = false;
    s_.friction = rules_.rolling_friction;
    s_.wet_braking = false;
    s_.time_s = s_.xe_ft = s_.ze_ft = 0.0;
    s_.pitch_rate_rps = 0.0;
    at_runway();
    s_.gamma_rad = 0.0;
    s_.alpha_rad = model_.wing_incidence_rad;
    s_.qs_lb = half_rho_s(model_, s_) * s_.airspeed_fps * s_.airspeed_fps;
    s_.gn = 1.0;
    s_.gt = 0.0;
    equations_of_motion(model_, s_, EomMode::solve_alpha_tangential);
    if (!check_trim("liftoff")) return Next::stop;
    liftoff_alpha_rad_ = s_.alpha_rad;
    s_.theta_rad = s_.alpha_rad - model_.wing_incidence_rad;
    const double alpha_deg = s_.alpha_rad * degrees_per_radian;
    if (liftoff_alpha_rad_ < model_.wing_incidence_rad) {
      fail(TakeoffStatus::liftoff_attitude_negative, "LIFTOFF_ATTITUDE_NEGATIVE",
           "AIRPLANE LIFTS OFF AT ALPHA = " + format_fixed(alpha_deg, 3) +
               " DEG (below the wing incidence: the attitude at liftoff would be negative)");
      return Next::stop;
    }
    if (s_.alpha_rad <= model_.ground_contact_alpha_rad) {
      log_.row(model_, s_, 1);
      out_.liftoff_cl = s_.cl;
      out_.liftoff_cd = s_.cd;
      return Next::go_on;
    }
    log_.row(model_, s_, 2);
    if (++raises_ > log_.limits().max_liftoff_speed_raises) {
      fail(TakeoffStatus::liftoff_speed_not_found, "LIFTOFF_SPEED_NOT_FOUND",
           "the liftoff alpha stays above the ground-contact angle after " +
               std::to_string(log_.limits().max_liftoff_speed_raises) + " raises of VLO");
      return Next::stop;
    }
    double factor;
    std::string reference;
    if (stall_governs_) {
      vlof_fps_ = s_.stall_speed_fps *
                  (std::sqrt(1.0 + rules_.liftoff_load_factor_increment) + raises_ / 100.0);
      factor = vlof_fps_ / s_.stall_speed_fps;
      reference = "VSTALL";
    } else {
      factor = rules_.liftoff_speed_ratio + raises_ / 100.0;
      vlof_fps_ = vmca_fps_ * factor;
      reference = "VMCAIR";
    }
    log_.warn("VLO_INCREASED", Severity::info,
              "AIRPLANE LIFTS OFF AT ALPHA = " + format_fixed(alpha_deg, 3) + " DEG  VLO INCREASED TO " +
                  format_fixed(factor, 3) + " TIMES " + reference);
  }
}

// 250: rate of climb available at liftoff with an engine out.
void TakeoffRun::climb_at_liftoff() {
  s_.alpha_rad = model_.wing_incidence_rad;
  s_.qs_lb = half_rho_s(model_, s_) * s_.airspeed_fps * s_.airspeed_fps;
  equations_of_motion(model_, s_, EomMode::solve_alpha_gamma);
  s_.theta_rad = s_.alpha_rad - model_.wing_incidence_rad + s_.gamma_rad;
  out_.climb_rate_at_liftoff_fpm = 60.0 * s_.airspeed_fps * std::sin(s_.gamma_rad);
  log_.row(model_, s_, 3);
  check_trim("liftoff climb");
}

// 590-620: integrate backwards from liftoff while the nose comes down at the
// rotation rate, to the rotation speed VR where the attitude is zero.
Next TakeoffRun::integrate_rotation() {
  at_runway();
  s_.time_s = s_.xe_ft = s_.ze_ft = 0.0;
  s_.theta_rad = liftoff_alpha_rad_ - model_.wing_incidence_rad;
  s_.xe_dot = vlof_fps_;
  s_.ze_dot = 0.0;
  s_.integrate = Integrate::with_attitude;
  s_.pitch_rate_rps = rules_.rotation_rate_dps * radians_per_degree;
  s_.step_s = rotation_step_s;
  s_.gill_pass = 1;
  log_.start_segment();
  if (converged()) {
    if (advance({Event::Kind::attitude_falls_to_zero}, no_time_limit(), 4) != Advance::event) {
      fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the rotation segment did not end");
      return Next::stop;
    }
    rotation_back_s_ = 0.0;
    vr_fps_ = s_.airspeed_fps;
    s_.alpha_rad = model_.wing_incidence_rad;
    s_.theta_rad = 0.0;
    return Next::go_on;
  }
  double previous_fps;
  for (;;) {
    previous_fps = s_.airspeed_fps;
    if (!step(EomMode::ground, 4)) {
      fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the rotation segment did not end");
      return Next::stop;
    }
    if (s_.alpha_rad - model_.wing_incidence_rad > 0.0) continue;
    break;
  }
  const double overshoot = s_.alpha_rad - model_.wing_incidence_rad;
  rotation_back_s_ = 0.0;
  vr_fps_ = s_.airspeed_fps;  // when the step lands exactly on zero attitude
  if (overshoot < 0.0) {
    rotation_back_s_ = -overshoot / s_.pitch_rate_rps;
    s_.alpha_rad = model_.wing_incidence_rad;
    s_.theta_rad = 0.0;
    vr_fps_ = s_.airspeed_fps + rotation_back_s_ * (s_.airspeed_fps - previous_fps) / s_.step_s;
  }
  return Next::go_on;
}

// 190-620 for the current VLO. Nothing in them depends on V1, so when the
// balancing iteration comes back with the same VLO the stored outcome serves
// (bit for bit what computing it again gives).
Next TakeoffRun::liftoff_to_rotation() {
  if (memo_.valid && memo_.vlof_fps == vlof_fps_) {
    const int evaluations = s_.equation_evaluations;  // the stored outcome costs none
    s_ = memo_.state;
    s_.equation_evaluations = evaluations;
    liftoff_alpha_rad_ = memo_.liftoff_alpha_rad;
    vr_fps_ = memo_.vr_fps;
    rotation_back_s_ = memo_.rotation_back_s;
    log_.replay(memo_.rows);
    return Next::go_on;
  }
  if (liftoff_alpha() == Next::stop) return Next::stop;
  const size_t first_row = log_.row_count() == 0 ? 0 : log_.row_count() - 1;  // the segment 1 row
  climb_at_liftoff();
  if (integrate_rotation() == Next::stop) return Next::stop;
  memo_.valid = true;
  memo_.vlof_fps = vlof_fps_;
  memo_.state = s_;
  memo_.liftoff_alpha_rad = liftoff_alpha_rad_;
  memo_.vr_fps = vr_fps_;
  memo_.rotation_back_s = rotation_back_s_;
  memo_.rows = log_.rows_since(first_row);
  return Next::go_on;
}

// 620-660: VR must not be below V1; then the rotation segment's distance.
Next TakeoffRun::finish_rotation() {
  if (vr_fps_ < v1_fps_ && v1_fps_ - vr_fps_ > 0.1) {
    // 630: empirical factor to improve the estimate of the speed needed.
    if (++vr_corrections_ > log_.limits().max_rotation_speed_corrections) {
      fail(TakeoffStatus::liftoff_speed_not_found, "ROTATION_SPEED_NOT_FOUND",
           "VR stays below V1 after raising the liftoff speed " +
               std::to_string(log_.limits().max_rotation_speed_corrections) + " times");
      return Next::stop;
    }
    vlof_fps_ += 0.75 * (v1_fps_ - vr_fps_);
    log_.warn("VLO_INCREASED_FOR_VR", Severity::info,
              "VR " + format_fixed(vr_fps_ * knots_per_fps, 2) + " KTS below V1: liftoff speed raised to " +
                  format_fixed(vlof_fps_ * knots_per_fps, 2) + " KTS");
    return Next::retry;
  }
  if (rotation_back_s_ > 0.0) {
    s_.xe_ft += (0.5 * (s_.airspeed_fps + vr_fps_) - s_.headwind_fps) * rotation_back_s_;
    s_.airspeed_fps = vr_fps_;
    s_.time_s += rotation_back_s_;
  }
  seg2_ = -s_.xe_ft;
  time2_ = -s_.time_s;
  condition_row(std::abs(s_.airspeed_fps - v1_fps_) <= 1.0 ? 7 : 5);
  return Next::go_on;
}

// 670-690: from VR backwards to the engine failure speed V1, engine out.
Next TakeoffRun::acceleration_vr_to_v1() {
  if (converged() ? vr_fps_ <= v1_fps_ : std::abs(vr_fps_ - v1_fps_) <= 1.0) {
    seg3_ = time3_ = 0.0;  // the listing skips the segment (docs/method.md)
    return Next::go_on;
  }
  s_.time_s = 0.0;
  s_.integrate = Integrate::speed_distance;
  s_.step_s = acceleration_step_s;
  s_.xe_ft = s_.ze_ft = 0.0;
  s_.theta_rad = 0.0;
  s_.xe_dot = vr_fps_;
  s_.ze_dot = 0.0;
  s_.gill_pass = 1;
  s_.airspeed_fps = vr_fps_;
  log_.start_segment();
  if (converged()) {
    if (advance({Event::Kind::airspeed_falls_to, v1_fps_}, no_time_limit(), 6) != Advance::event) {
      fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT",
           "integrating back from VR never reached V1 (the engine-out aircraft does not accelerate)");
      return Next::stop;
    }
    s_.airspeed_fps = v1_fps_;
    seg3_ = -s_.xe_ft;
    time3_ = -s_.time_s;
    condition_row(7);
    return Next::go_on;
  }
  double previous_fps;
  do {
    previous_fps = s_.airspeed_fps;
    if (!step(EomMode::ground, 6)) {
      fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT",
           "integrating back from VR never reached V1 (the engine-out aircraft does not accelerate)");
      return Next::stop;
    }
  } while (s_.airspeed_fps > v1_fps_);  // step() has stopped any non-finite speed
  if (s_.airspeed_fps < v1_fps_) {
    const double dt = s_.step_s * ((s_.airspeed_fps - v1_fps_) / (s_.airspeed_fps - previous_fps));
    s_.time_s -= dt;
    s_.xe_ft -= ((s_.airspeed_fps + v1_fps_) * 0.5 - s_.headwind_fps) * dt;
    s_.airspeed_fps = v1_fps_;
  }
  seg3_ = -s_.xe_ft;
  time3_ = -s_.time_s;
  condition_row(7);
  return Next::go_on;
}

// 700-740: from V1 to stop: engine-out thrust for the reaction time, then
// idle; brakes, reverse thrust and lift dumpers after the braking delay.
Next TakeoffRun::abort_to_stop() {
  s_.airspeed_fps = v1_fps_;
  start_roll_to_stop(abort_step_s, v1_fps_);
  if (converged()) return converged_abort_to_stop();
  const bool stopped = roll_to_stop(8, [&] {
    if (s_.time_s + 0.1 * s_.step_s >= rules_.reaction_time_s) idle_after_reaction();
    if (s_.time_s + 0.1 * s_.step_s >= rules_.reaction_time_s + rules_.braking_delay_s) brake_after_delay();
  });
  if (!stopped) {
    fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the aborted takeoff never stopped");
    return Next::stop;
  }
  return stopped_after_abort();
}

Next TakeoffRun::stopped_after_abort() {
  s_.airspeed_fps = s_.headwind_fps;
  seg5_ = s_.xe_ft;
  time5_ = s_.time_s;
  condition_row(9);
  return Next::go_on;
}

// The same run with the switches at their exact times: full thrust until the
// reaction time, idle until the braking delay has passed, then brakes.
Next TakeoffRun::converged_abort_to_stop() {
  const Event stop{Event::Kind::ground_speed_falls_to_zero};
  const double idle_at_s = rules_.reaction_time_s;
  const double brakes_at_s = rules_.reaction_time_s + rules_.braking_delay_s;
  Advance a = Advance::time_limit;
  if (idle_at_s > 0.0) a = advance(stop, idle_at_s, 8);
  if (a == Advance::time_limit) {
    idle_after_reaction();
    if (brakes_at_s > s_.time_s) a = advance(stop, brakes_at_s, 8);
  }
  if (a == Advance::time_limit) {
    brake_after_delay();
    a = advance(stop, no_time_limit(), 8);
  }
  if (a != Advance::event) {
    fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the aborted takeoff never stopped");
    return Next::stop;
  }
  return stopped_after_abort();
}

// 750-795: balance the continued (VLO to V1) and aborted (V1 to stop)
// distances by moving V1 along the secant of their difference.
Next TakeoffRun::balance() {
  const double continued = seg2_ + seg3_;
  if (continued <= seg5_ && ibal_ == 0) {
    out_.status = TakeoffStatus::balanced_at_vmcg;
  } else if (std::abs(continued - seg5_) <= model_.numerics.balance_tolerance_ft) {
    out_.status = TakeoffStatus::balanced;
  } else if (ibal_ > model_.numerics.max_balance_iterations) {
    out_.status = TakeoffStatus::not_balanced;
    log_.warn("FIELD_NOT_BALANCED", Severity::error,
              "FIELD NOT BALANCED after " + std::to_string(ibal_) + " iterations: continued and aborted differ by " +
                  format_fixed(continued - seg5_, 2) + " FT");
    return Next::go_on;
  } else {
    double v_new, d3, d4;
    if (ibal_ == 0) {
      v_old_ = v1_fps_;
      d1_ = continued;
      d2_ = seg5_;
      v_new = v1_fps_ + 10.0;
      d3 = d1_ * (vlof_fps_ - v_new) / (vlof_fps_ - v_old_);
      d4 = d2_ * v_new / v_old_;
    } else {
      d3 = continued;
      d4 = seg5_;
      v_new = v1_fps_;
    }
    ++ibal_;
    v1_fps_ = v_old_ + ((d2_ - d1_) * (v_new - v_old_) / (d3 + d2_ - d1_ - d4));
    if (ibal_ != 1) {
      v_old_ = v_new;
      d1_ = d3;
      d2_ = d4;
    }
    if (!std::isfinite(v1_fps_) || v1_fps_ <= 0.0) {
      fail(TakeoffStatus::not_balanced, "BALANCE_DIVERGED",
           "the balancing iteration produced no usable engine failure speed");
      return Next::stop;
    }
    log_.warn("FIELD_NOT_BALANCED", Severity::info,
              "FIELD NOT BALANCED     NEW V1 SPEED = " + format_fixed(v1_fps_ * knots_per_fps, 2) + " KTS");
    log_.set_iteration(ibal_);
    return Next::retry;
  }
  log_.warn("FIELD_BALANCED", Severity::info, "FIELD BALANCED IN " + std::to_string(ibal_) + " ITERATIONS");
  return Next::go_on;
}

// 800-840: all engines from V = 0 to V1.
Next TakeoffRun::ground_run_to_v1() {
  s_.step_s = ground_run_step_s;
  start_from_rest(Engines::all);  // ENGNO back to all engines, NENG 0
  s_.gill_pass = 1;
  log_.start_segment();
  if (converged()) {
    if (advance({Event::Kind::airspeed_rises_to, v1_fps_}, no_time_limit(), 10) != Advance::event) {
      fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the ground run never reached V1");
      return Next::stop;
    }
    s_.airspeed_fps = v1_fps_;
    return reached_v1();
  }
  double previous_fps;
  do {
    previous_fps = s_.airspeed_fps;
    if (!step(EomMode::ground, 10)) {
      fail(TakeoffStatus::integration_limit, "INTEGRATION_LIMIT", "the ground run never reached V1");
      return Next::stop;
    }
  } while (s_.airspeed_fps < v1_fps_);
  if (s_.airspeed_fps > v1_fps_) {
    const double dt = -s_.step_s * (s_.airspeed_fps - v1_fps_) / (s_.airspeed_fps - previous_fps);
    s_.xe_ft += ((s_.airspeed_fps + v1_fps_) * 0.5 - s_.headwind_fps) * dt;
    s_.time_s += dt;
    s_.airspeed_fps = v1_fps_;
  }
  return reached_v1();
}

Next TakeoffRun::reached_v1() {
  seg1_ = s_.xe_ft;
  time1_ = s_.time_s;
  condition_row(11);
  return Next::go_on;
}

// What is known of the speeds, also when a run ends early.
void TakeoffRun::report_speeds() {
  out_.v1_kt = v1_fps_ * knots_per_fps;
  out_.vr_kt = vr_fps_ * knots_per_fps;
  out_.vlof_kt = vlof_fps_ * knots_per_fps;
  out_.vstall_kt = s_.stall_speed_fps * knots_per_fps;
  out_.vmcg_kt = rules_.vmcg_kt;
  out_.vmca_kt = rules_.vmca_kt;
}

// 950: the summary.
void TakeoffRun::summarize() {
  report_speeds();
  out_.continued_distance_ft = seg1_ + seg2_ + seg3_;
  out_.continued_time_s = time1_ + time2_ + time3_;
  out_.aborted_distance_ft = seg1_ + seg5_;
  out_.aborted_time_s = time1_ + time5_;
  out_.balanced_field_length_ft = std::max(out_.continued_distance_ft, out_.aborted_distance_ft);
  out_.ground_run_to_v1_ft = seg1_;
  out_.ground_run_to_v1_s = time1_;
  out_.rotation_ft = seg2_;
  out_.rotation_s = time2_;
  out_.v1_to_vr_ft = seg3_;
  out_.v1_to_vr_s = time3_;
  out_.stop_from_v1_ft = seg5_;
  out_.stop_from_v1_s = time5_;
  out_.balance_iterations = ibal_;
  out_.liftoff_alpha_deg = liftoff_alpha_rad_ * degrees_per_radian;
  out_.liftoff_speed_set_by_stall = stall_governs_;
  out_.liftoff_speed_factor = stall_governs_ ? vlof_fps_ / s_.stall_speed_fps : vlof_fps_ / vmca_fps_;
  if (v1_fps_ < vmcg_fps_)
    log_.warn("V1_BELOW_VMCG", Severity::warning, "the balanced V1 is below the ground minimum control speed");
}

TakeoffResult TakeoffRun::run() {
  at_runway();
  vmca_fps_ = rules_.vmca_kt * fps_per_knot;
  vmcg_fps_ = rules_.vmcg_kt * fps_per_knot;
  v1_fps_ = vmcg_fps_;
  set_liftoff_speed();
  for (;;) {
    if (log_.past_deadline()) {
      out_.status = TakeoffStatus::deadline_exceeded;
      log_.warn("DEADLINE_EXCEEDED", Severity::error, "the compute deadline passed before the run finished");
      return stopped();
    }
    if (liftoff_to_rotation() == Next::stop) return stopped();
    const Next rotation = finish_rotation();
    if (rotation == Next::stop) return stopped();
    if (rotation == Next::retry) continue;
    if (acceleration_vr_to_v1() == Next::stop) return stopped();
    if (abort_to_stop() == Next::stop) return stopped();
    const Next balanced = balance();
    if (balanced == Next::stop) return stopped();
    if (balanced == Next::go_on) break;
  }
  if (ground_run_to_v1() == Next::stop) return stopped();
  summarize();
  if (rules_.screen_height_ft) screen_paths();
  return finished();
}

// Ours, when a screen height is asked for: past the 1973 liftoff with the
// engine out, and the all-engines takeoff through the 1973 VR, to the screen.
void TakeoffRun::screen_paths() {
  const double screen_ft = *rules_.screen_height_ft;
  TakeoffPath engine_out;
  engine_out.v1_kt = out_.v1_kt;
  engine_out.vr_kt = out_.vr_kt;
  set_engines(Engines::one_out);
  at_runway();
  s_.throttle = 1.0;
  s_.reverse_on = s_.dumpers_on = s_.wet_braking = false;
  s_.friction = rules_.rolling_friction;
  s_.xe_ft = out_.continued_distance_ft;
  s_.time_s = out_.continued_time_s;
  s_.xe_dot = vlof_fps_;
  s_.ze_ft = s_.ze_dot = 0.0;
  s_.theta_rad = liftoff_alpha_rad_ - model_.wing_incidence_rad;
  climb_path(screen_ft, false, engine_out);
  out_.engine_out_path = engine_out;
  TakeoffPath all_engines;
  all_engines_path(vr_fps_, screen_ft, all_engines);
  out_.all_engines_path = all_engines;
}

}  // namespace

TakeoffResult detail::solve_1973_takeoff(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                                         const SolveOptions& options) {
  return TakeoffRun(aircraft, env, rules, options).run();
}

TakeoffResult solve_takeoff(const Aircraft& aircraft, const Conditions& conditions, const TakeoffRules& rules,
                            const SolveOptions& options) {
  validate(conditions);
  validate(rules);
  validate(options.accuracy);
  const RunEnvironment env =
      resolve_environment(aircraft, conditions, rules.standard, rules.wind_factors, rules.braking_friction);
  if (rules.standard == RuleSet::far_25) return solve_far25_takeoff(aircraft, env, rules, options);
  return TakeoffRun(aircraft, env, rules, options).run();
}

}  // namespace milstol
