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
        rules_(r) {}

  LandingResult run();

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
  void summarize();
  void report_speeds();
  LandingResult stopped() {
    report_speeds();
    return out_;
  }
  void raise_approach_speed();

  const LandingRules& rules_;
  double approach_fps_ = 0;     // VAPF
  double approach_factor_ = 0;  // APV
  int raises_ = 0;              // IAPV
  int gamma_resets_ = 0;        // IGAM
  double touchdown_gamma_rad_ = 0;  // GAMTR
  double air_time_s_ = 0, air_distance_ft_ = 0;            // TIME1, DIST1
  double nosedown_time_s_ = 0, nosedown_distance_ft_ = 0;  // TIME2, DIST2
  bool dumpers_reported_ = false, brakes_reported_ = false, reverse_reported_ = false;
};

}  // namespace milstol::detail
