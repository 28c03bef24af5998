// The far-25 landing (14 CFR 25.125): from the screen height down the
// steady approach, an optional flare integrated in the two-degree-of-freedom
// equations, touchdown, and the rollout with the lift dumpers, brakes and
// (off a dry runway) reverse thrust each coming on its delay after
// touchdown, while the nose comes down; then the operating factors of
// 14 CFR 121.195 against the landing distance available.
// docs/method.md, "far-25: the landing".
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "equations_of_motion.hpp"
#include "landing_run.hpp"
#include "milstol/constants.hpp"
#include "speed_margins.hpp"

namespace milstol::detail {
namespace {

using constants::degrees_per_radian;
using constants::fps_per_knot;
using constants::gravity_fps2;
using constants::knots_per_fps;
using constants::radians_per_degree;

constexpr double flare_step_s = 0.1;
constexpr double rollout_step_s = 0.2;      // as the listing's landing roll
constexpr double max_flare_s = 30.0;
constexpr double dry_factor = 1.0 / 0.6;    // 121.195(b): within 60 % of the effective length
constexpr double wet_factor = 1.15;         // 121.195(d): 115 % of that when wet or slippery
constexpr double vref_vmcl_margin = 1.0;    // 25.125(b)(2)(ii): VREF >= VMCL
constexpr int glide_segment = 30, flare_segment = 31, nosedown_segment = 32, rollout_segment = 33;

}  // namespace

// The steady approach from the screen to the flare's initiation (or to
// touchdown), its ground distance counting the wind, then the flare.
Next LandingRun::far25_air() {
  far_.screen_height_ft = rules_.obstacle_height_ft;
  s_.gamma_rad = touchdown_gamma_rad_;
  const double glide_rad = model_.sloped ? s_.gamma_rad - model_.slope_rad : s_.gamma_rad;  // to the surface
  if (!(glide_rad < 0.0)) {
    fail(LandingStatus::gamma_not_negative, "GAMMA_NOT_NEGATIVE",
         "the approach is not steeper than the runway: it never reaches the surface");
    return Next::stop;
  }
  const double flare_ft = rules_.flare ? rules_.flare->initiation_height_ft : 0.0;
  const double v = approach_fps_;
  air_time_s_ = (rules_.obstacle_height_ft - flare_ft) / (v * std::sin(-glide_rad));
  air_distance_ft_ = air_time_s_ * (v * std::cos(glide_rad) - s_.headwind_fps);
  far_.glide_distance_ft = air_distance_ft_;
  s_.time_s = air_time_s_;
  s_.xe_ft = air_distance_ft_;
  s_.ze_ft = flare_ft;
  s_.airspeed_fps = v;
  at_height(flare_ft);
  trim_glide();
  if (!check_trim(rules_.flare ? "the flare's initiation" : "touchdown")) return Next::stop;
  s_.theta_rad = s_.alpha_rad - model_.wing_incidence_rad + s_.gamma_rad;
  log_.row(model_, s_, glide_segment);
  report_throttle(glide_segment);
  touchdown_gamma_to_runway_rad_ = glide_rad;
  touchdown_attitude_rad_ = s_.theta_rad - model_.slope_rad;
  touchdown_speed_fps_ = v;
  if (!rules_.flare) return Next::go_on;
  return far25_flare(glide_rad);
}

// In the runway's frame, the approach's throttle held: the nose comes up at
// the flare's pitch rate until the sink rate is down to the touchdown sink
// rate, then the attitude is held to touchdown.
Next LandingRun::far25_flare(double glide_rad) {
  const Flare& f = *rules_.flare;
  far_.flare = true;
  const double v = approach_fps_;
  s_.integrate = Integrate::with_height;
  s_.xe_dot = v * std::cos(glide_rad);
  s_.ze_dot = v * std::sin(glide_rad);
  s_.theta_rad = touchdown_attitude_rad_;
  s_.pitch_rate_rps = f.pitch_rate_dps ? *f.pitch_rate_dps * radians_per_degree
                                       : *f.load_factor_increment * gravity_fps2 / v;  // dgamma/dt = dn g / V
  s_.step_s = flare_step_s;
  s_.gill_pass = 1;
  log_.start_segment();
  const double start_s = s_.time_s, start_ft = s_.xe_ft;
  Advance a = integrate_until({Event::Kind::flare_ends, 0.0, f.touchdown_sink_rate_fps}, start_s + max_flare_s,
                              flare_segment);
  if (a == Advance::event && s_.ze_ft > 1e-9) {
    s_.pitch_rate_rps = 0.0;
    a = integrate_until({Event::Kind::height_falls_to_zero}, start_s + max_flare_s, flare_segment);
  }
  if (a != Advance::event) {
    fail(LandingStatus::integration_limit, "INTEGRATION_LIMIT", "the flare did not reach the runway within 30 s");
    return Next::stop;
  }
  far_.flare_distance_ft = s_.xe_ft - start_ft;
  far_.flare_time_s = s_.time_s - start_s;
  air_distance_ft_ = s_.xe_ft;
  air_time_s_ = s_.time_s;
  touchdown_gamma_to_runway_rad_ = std::atan2(s_.ze_dot, s_.xe_dot);
  touchdown_attitude_rad_ = s_.theta_rad;
  touchdown_speed_fps_ = std::hypot(s_.xe_dot, s_.ze_dot);
  if (touchdown_attitude_rad_ > model_.ground_contact_alpha_rad - model_.wing_incidence_rad)
    log_.warn("TAIL_STRIKE", Severity::warning,
              "the flare ends at an attitude of " + format_fixed(touchdown_attitude_rad_ * degrees_per_radian, 2) +
                  " DEG, beyond the ground-contact angle");
  return Next::go_on;
}

// Touchdown to rest: idle, rolling friction, the nose down at the rotation
// rate; every device on its delay from touchdown, whether the nose is down
// yet or not.
Next LandingRun::far25_rollout() {
  out_.touchdown_theta_deg = (touchdown_attitude_rad_ + model_.slope_rad) * degrees_per_radian;
  out_.touchdown_sink_rate_fpm = 60.0 * touchdown_speed_fps_ * std::sin(touchdown_gamma_to_runway_rad_);
  far_.touchdown_airspeed_kt = touchdown_speed_fps_ * knots_per_fps;
  far_.touchdown_sink_rate_fps = -touchdown_speed_fps_ * std::sin(touchdown_gamma_to_runway_rad_);
  if (touchdown_attitude_rad_ < -0.001) {
    fail(LandingStatus::nosewheel_first, "NOSEWHEEL_FIRST",
         "the touchdown attitude is below the runway's: it lands nosewheel first");
    return Next::stop;
  }
  s_.time_s = s_.xe_ft = s_.ze_ft = 0.0;
  s_.throttle = 0.0;
  s_.xe_dot = touchdown_speed_fps_ * std::cos(touchdown_gamma_to_runway_rad_);
  s_.ze_dot = 0.0;
  s_.gamma_rad = 0.0;
  s_.theta_rad = std::max(0.0, touchdown_attitude_rad_);
  s_.integrate = Integrate::with_attitude;
  const double rate_rps = rules_.rotation_rate_dps * radians_per_degree;
  s_.pitch_rate_rps = -rate_rps;
  s_.friction = rules_.rolling_friction;
  s_.wet_braking = false;
  s_.step_s = rollout_step_s;
  s_.gill_pass = 1;
  log_.start_segment();
  const auto passed = [&](double delay_s) { return s_.time_s >= delay_s; };
  std::vector<double> switches_s = {rules_.dumper_delay_s, rules_.brake_delay_s};
  if (reverse_credited_) switches_s.push_back(rules_.reverse_delay_s);
  double nosedown_s = s_.theta_rad / rate_rps;
  bool nose_up = true;
  const Event rest{Event::Kind::ground_speed_falls_to_zero};
  switch_rollout_aids(passed);
  for (;;) {
    double next_s = std::numeric_limits<double>::infinity();
    for (double at_s : switches_s)
      if (at_s > s_.time_s) next_s = std::min(next_s, at_s);
    if (nose_up) next_s = std::min(next_s, nosedown_s);
    const Advance a = integrate_until(rest, next_s, nose_up ? nosedown_segment : rollout_segment);
    if (a == Advance::event) break;
    if (a != Advance::time_limit) {
      fail(LandingStatus::integration_limit, "INTEGRATION_LIMIT", "the landing roll never stopped");
      return Next::stop;
    }
    if (nose_up && s_.time_s >= nosedown_s) {
      nose_up = false;
      s_.theta_rad = 0.0;
      s_.pitch_rate_rps = 0.0;
      s_.integrate = Integrate::speed_distance;
      nosedown_time_s_ = s_.time_s;
      nosedown_distance_ft_ = s_.xe_ft;
      out_.nosedown_speed_kt = s_.airspeed_fps * knots_per_fps;
    }
    switch_rollout_aids(passed);
  }
  if (nose_up) {  // at rest before the nose came down
    nosedown_time_s_ = s_.time_s;
    nosedown_distance_ft_ = s_.xe_ft;
  }
  return stopped_on_runway();
}

void LandingRun::far25_summary() {
  // The rollout's distance and time run on from touchdown through the nosedown.
  summarize(s_.xe_ft - nosedown_distance_ft_, s_.time_s - nosedown_time_s_);

  far_.landing_distance_ft = out_.total_distance_ft;
  far_.reverse_thrust_credited = reverse_credited_;
  far_.dry_landing_distance_ft = wet_ ? dry_landing_distance_ft_ : far_.landing_distance_ft;
  far_.operating_factor = wet_ ? dry_factor * wet_factor : dry_factor;
  far_.required_landing_distance_ft = far_.dry_landing_distance_ft * far_.operating_factor;
  if (lda_)
    far_.landing_distance_available =
        DistanceCheck{far_.required_landing_distance_ft, *lda_, far_.required_landing_distance_ft <= *lda_};
  far_.vref = speed_margins(approach_fps_ * knots_per_fps, vsr0_fps_ * knots_per_fps, rules_.vref_stall_margin,
                            rules_.vmca_kt, vref_vmcl_margin);
  out_.far25 = far_;
}

LandingResult solve_far25_landing(const Aircraft& aircraft, const RunEnvironment& env, const LandingRules& rules,
                                  const SolveOptions& options) {
  if (!env.wet) return LandingRun(aircraft, env, rules, options).run();
  SolveOptions quiet = options;
  quiet.record_history = false;
  const LandingResult dry = LandingRun(aircraft, dry_runway(env), rules, quiet).run();
  LandingRun wet(aircraft, env, rules, options);
  wet.set_dry_landing_distance(dry.status == LandingStatus::ok ? dry.total_distance_ft : 0.0);
  LandingResult out = wet.run();
  out.equation_evaluations += dry.equation_evaluations;
  if (dry.status != LandingStatus::ok && out.status == LandingStatus::ok) {
    out.status = dry.status;
    out.warnings.push_back({"DRY_LANDING_FAILED", Severity::error,
                            std::string("the same runway dry, which the operating factors multiply, ended ") +
                                to_string(dry.status)});
  }
  return out;
}

}  // namespace milstol::detail
