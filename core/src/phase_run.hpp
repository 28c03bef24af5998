#pragma once
// What the takeoff and the landing runs share: the model and state of one
// run, its log, and the way a run fails, steps and checks its trims.
#include <cmath>
#include <limits>
#include <string>

#include "adaptive.hpp"
#include "executive.hpp"
#include "integration.hpp"
#include "milstol/solver.hpp"
#include "run_log.hpp"

namespace milstol::detail {

template <typename Result, typename Status>
class PhaseRun {
 protected:
  PhaseRun(const Aircraft& aircraft, const AlphaLimits& limits, double flap_deg, const RunEnvironment& env,
           const SolveOptions& o, const char* tailwind_note)
      : model_(aircraft, limits, flap_deg, env.conditions.atmosphere),
        s_(start_run(model_, env)),
        log_(o, out_.warnings, out_.history),
        runway_ft_(env.conditions.runway_altitude_ft) {
    model_.numerics = Numerics::for_accuracy(o.accuracy);
    model_.set_runway(env.slope_rad, env.braking);
    out_.runway = env.report;
    if (env.headwind_kt < 0.0) log_.warn("TAILWIND", Severity::warning, tailwind_note);
  }

  // The result to return, with what the run cost.
  const Result& finished() {
    out_.equation_evaluations = s_.equation_evaluations;
    return out_;
  }

  // Ends the run with `status`, or with deadline_exceeded when that is why.
  // Only the first failure of a run is reported.
  void fail(Status status, const char* code, std::string message) {
    if (failed_) return;
    failed_ = true;
    const bool late = log_.deadline_hit() || log_.past_deadline();
    out_.status = late ? Status::deadline_exceeded : status;
    log_.warn(late ? "DEADLINE_EXCEEDED" : code, Severity::error,
              late ? "the compute deadline passed before the run finished" : std::move(message));
  }

  // One integration step of `segment`, logged; false past the step cap or
  // the deadline, or when the state stops being finite numbers (an aircraft
  // pushed outside anything its tables can say).
  bool step(EomMode mode, int segment) {
    if (!log_.count_step()) return false;
    integration_step(model_, s_, mode);
    if (!std::isfinite(s_.airspeed_fps) || !std::isfinite(s_.xe_ft) || !std::isfinite(s_.theta_rad)) {
      fail(Status::integration_limit, "NON_FINITE_STATE",
           "segment " + std::to_string(segment) + " produced a speed or distance that is not a finite number");
      return false;
    }
    log_.row(model_, s_, segment, true);
    return true;
  }

  // Converged mode: advance `segment` to the event or the time limit, each
  // accepted step logged and counted against the step cap and deadline.
  Advance advance(const Event& event, double time_limit_s, int segment) {
    struct Observer final : StepObserver {
      PhaseRun& run;
      int segment;
      Observer(PhaseRun& r, int seg) : run(r), segment(seg) {}
      bool accepted_step() override {
        if (!run.log_.count_step()) return false;
        run.log_.row(run.model_, run.s_, segment, true);
        return true;
      }
    } observer(*this, segment);
    const Advance a = advance_adaptive(model_, s_, event, time_limit_s, observer);
    if (a == Advance::non_finite)
      fail(Status::integration_limit, "NON_FINITE_STATE",
           "segment " + std::to_string(segment) + " produced a speed or distance that is not a finite number");
    return a;
  }
  // Our segments (not the listing's): integrate forward from the current
  // state until `event` or the time `time_limit_s`, whichever comes first.
  // Faithful: Gill's method at s_.step_s, a last step shortened to land on
  // the time limit, the event found by linear interpolation of the
  // integrated variables between the two steps around it (as the listing
  // finds its events). Converged: the adaptive integrator. On `event` and
  // `time_limit` the state is there with its forces evaluated; otherwise the
  // run has failed (step cap, deadline, a state that is not finite).
  Advance integrate_until(const Event& event, double time_limit_s, int segment) {
    if (converged()) return advance(event, time_limit_s, segment);
    const EomMode mode = s_.integrate == Integrate::with_height ? EomMode::given_alpha_gamma : EomMode::ground;
    const double nominal_s = s_.step_s;
    const double direction = nominal_s < 0.0 ? -1.0 : 1.0;
    double g = event_value_at(model_, s_, event);
    evaluate_at_state(model_, s_, mode);
    if (event.kind != Event::Kind::none && g <= 0.0) return Advance::event;
    for (;;) {
      const double remaining_s = (time_limit_s - s_.time_s) * direction;
      if (remaining_s <= 0.0) return Advance::time_limit;
      const bool to_limit = remaining_s <= std::abs(nominal_s) * (1.0 + 1e-9);
      if (to_limit && remaining_s != std::abs(nominal_s)) {
        s_.step_s = remaining_s * direction;
        s_.gill_pass = 1;  // Gill's registers hold for one step size only
      }
      const FlightState before = s_;
      if (!step(mode, segment)) {
        s_.step_s = nominal_s;
        return Advance::step_limit;
      }
      const double g_end = event_value_at(model_, s_, event);
      if (event.kind != Event::Kind::none && g_end <= 0.0) {
        const double f = g / (g - g_end);
        s_.time_s = before.time_s + f * (s_.time_s - before.time_s);
        s_.xe_ft = before.xe_ft + f * (s_.xe_ft - before.xe_ft);
        s_.xe_dot = before.xe_dot + f * (s_.xe_dot - before.xe_dot);
        s_.ze_ft = before.ze_ft + f * (s_.ze_ft - before.ze_ft);
        s_.ze_dot = before.ze_dot + f * (s_.ze_dot - before.ze_dot);
        s_.theta_rad = before.theta_rad + f * (s_.theta_rad - before.theta_rad);
        evaluate_at_state(model_, s_, mode);
        log_.row(model_, s_, segment);
        s_.step_s = nominal_s;
        s_.gill_pass = 1;
        return Advance::event;
      }
      g = g_end;
      if (to_limit) {
        s_.time_s = time_limit_s;
        evaluate_at_state(model_, s_, mode);
        s_.step_s = nominal_s;
        s_.gill_pass = 1;
        return Advance::time_limit;
      }
    }
  }

  // The start of the 1973 program's rolls to a stop (TAKEOFF 700, LANDING
  // 300): speed and distance integrated at `step_s` from a new origin of
  // time and distance, the attitude level and held, XEDOT = `xe_dot`.
  void start_roll_to_stop(double step_s, double xe_dot) {
    s_.integrate = Integrate::speed_distance;
    s_.step_s = step_s;
    s_.time_s = s_.xe_ft = s_.ze_ft = 0.0;
    s_.theta_rad = 0.0;
    s_.ze_dot = 0.0;
    s_.pitch_rate_rps = 0.0;
    s_.xe_dot = xe_dot;
    s_.gill_pass = 1;
    log_.start_segment();
  }

  // Faithful mode's roll to a stop, as the listing runs it: steps of
  // `segment` while the ground speed (XEDOT - VWF) is positive,
  // `switch_aids()` before each; then the last step, which took the ground
  // speed below zero, cut back to where it was zero. False when a step
  // failed (the caller says what did not stop).
  template <typename SwitchAids>
  bool roll_to_stop(int segment, SwitchAids switch_aids) {
    double previous_fps;
    do {
      previous_fps = s_.airspeed_fps;
      switch_aids();
      if (!step(EomMode::ground, segment)) return false;
    } while (s_.xe_dot - s_.headwind_fps > 0.0);
    if (s_.xe_dot - s_.headwind_fps < 0.0) {
      const double dt = (s_.headwind_fps - s_.xe_dot) / (previous_fps - s_.xe_dot) * s_.step_s;
      s_.xe_ft += (0.5 * (s_.headwind_fps + s_.xe_dot) - s_.headwind_fps) * dt;
      s_.time_s -= dt;
    }
    return true;
  }

  // The time limit that never comes, in the direction of the current step.
  double no_time_limit() const {
    return s_.step_s < 0.0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  }
  bool converged() const { return model_.numerics.converged; }

  // After a trim: a singular one ends the run, one that ran out of
  // evaluations is reported and the run goes on (as the listing did).
  bool check_trim(const char* where) {
    if (s_.trim_singular) {
      fail(Status::trim_failed, "TRIM_SINGULAR",
           std::string("the trim at ") + where + " has no solution (its derivatives vanish)");
      return false;
    }
    if (s_.trim_failures > 0) {
      log_.warn("TRIM_NOT_CONVERGED", Severity::warning,
                std::string("the trim at ") + where + " did not converge in 33 evaluations");
      s_.trim_failures = 0;
    }
    return true;
  }

  Model model_;
  FlightState s_;
  Result out_;
  RunLog log_;
  double runway_ft_;
  bool failed_ = false;
};

}  // namespace milstol::detail
