#pragma once
// The landing run (LANDING of section 2.2.2), shared by the 1973 method
// (landing.cpp) and the far-25 air distance, flare and rollout
// (far25_landing.cpp).
#include <string>

#include "phase_run.hpp"

namespace milstol::detail {

enum class Next { go_on, retry, stop };

class LandingRun : PhaseRun<LandingResult, LandingStatus> {
 public:
  LandingRun(const Aircraft& aircraft, const RunEnvironment& env, const LandingRules& r, const SolveOptions& o)
      : PhaseRun(aircraft, aircraft.definition().landing_limits, r.flap_deg, env, o,
                 "a tailwind makes the airspeed negative at the end of the roll; the 1973 equations treat "
                 "it as positive there"),
        rules_(r),
        far25_(r.standard == RuleSet::far_25),
        reverse_credited_(!far25_ || env.wet),
        wet_(env.wet),
        lda_(env.conditions.runway ? env.conditions.runway->distances.landing_distance_available_ft
                                   : std::nullopt) {}

  LandingResult run();
  // far-25 on a wet runway: the same runway's dry landing distance, which
  // the operating factors multiply (14 CFR 121.195(d)).
  void set_dry_landing_distance(double distance_ft) { dry_landing_distance_ft_ = distance_ft; }

 private:
  bool step(int segment) { return PhaseRun::step(EomMode::ground, segment); }
  void at_height(double height_ft) {
    set_altitude(model_, s_, runway_ft_ + model_.quarter_chord_height_ft + height_ft);
    s_.qs_lb = half_rho_s(model_, s_) * s_.airspeed_fps * s_.airspeed_fps;
  }
  // A steady glide at the current speed and gamma: alpha and throttle.
  void trim_glide() {
    s_.gn = 1.0;
    s_.gt = 0.0;
    s_.friction = 0.0;
    equations_of_motion(model_, s_, EomMode::solve_alpha_throttle);
  }
  // R/C available at full thrust with the critical engine out (125, 175).
  double climb_available(int segment);
  void report_throttle(int segment);

  void approach_speed();
  Next touchdown();
  Next obstacle();
  Next air_distance();
  Next touchdown_to_nosedown();
  Next nose_down();
  Next nosedown_to_stop();
  Next converged_nosedown_to_stop();
  Next stopped_on_runway();
  template <typename Passed>
  void switch_rollout_aids(Passed passed);
  // 350: the summary, given the braking segment's (nosedown to rest) distance and time.
  void summarize(double braking_ft, double braking_s);
  void report_speeds();
  LandingResult stopped() {
    report_speeds();
    return finished();
  }
  void raise_approach_speed();

  // far-25 (far25_landing.cpp): the glide from the screen and the flare,
  // the rollout with every device from touchdown after its delay.
  Next far25_air();
  Next far25_flare(double glide_rad);
  Next far25_rollout();
  void far25_summary();

  const LandingRules& rules_;
  double approach_fps_ = 0;     // VAPF
  double approach_factor_ = 0;  // APV
  int raises_ = 0;              // IAPV
  int gamma_resets_ = 0;        // IGAM
  double touchdown_gamma_rad_ = 0;  // GAMTR
  double air_time_s_ = 0, air_distance_ft_ = 0;            // TIME1, DIST1
  double nosedown_time_s_ = 0, nosedown_distance_ft_ = 0;  // TIME2, DIST2
  bool dumpers_reported_ = false, brakes_reported_ = false, reverse_reported_ = false;
  // far-25
  bool far25_;
  bool reverse_credited_;  // milstol-1973 always; far-25 off a dry runway only
  bool wet_;
  std::optional<double> lda_;
  double dry_landing_distance_ft_ = 0;
  double vsr0_fps_ = 0;
  double touchdown_gamma_to_runway_rad_ = 0, touchdown_attitude_rad_ = 0, touchdown_speed_fps_ = 0;
  Far25Landing far_;
};

// Dumpers, brakes and reverse thrust, each once its delay from touchdown has
// passed (`passed(delay_s)`), reported the first time.
template <typename Passed>
void LandingRun::switch_rollout_aids(Passed passed) {
  if (passed(rules_.dumper_delay_s)) s_.dumpers_on = true;
  if (passed(rules_.brake_delay_s)) {
    s_.friction = model_.braking.coefficient;  // BCOEF, or the surface's
    s_.wet_braking = model_.braking.wet_curve;
  }
  if (reverse_credited_ && passed(rules_.reverse_delay_s)) s_.reverse_on = true;
  if (s_.dumpers_on && !dumpers_reported_) {
    dumpers_reported_ = true;
    log_.warn("LIFT_DUMPERS_DEPLOYED", Severity::info, "LIFT DUMPERS DEPLOYED");
  }
  if (s_.friction == model_.braking.coefficient && !brakes_reported_) {
    brakes_reported_ = true;
    log_.warn("BRAKES_ON", Severity::info, "BRAKES ON");
  }
  if (s_.reverse_on && !reverse_reported_) {
    reverse_reported_ = true;
    s_.engine_mode = 1;
    log_.warn("REVERSE_THRUST_ON", Severity::info, "REVERSE THRUST ON");
  }
}

// The far-25 landing: on a wet runway the dry one first, for the factors.
LandingResult solve_far25_landing(const Aircraft& aircraft, const RunEnvironment& env, const LandingRules& rules,
                                  const SolveOptions& options);

}  // namespace milstol::detail
