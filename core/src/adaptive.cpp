#include "adaptive.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "integration.hpp"

namespace milstol::detail {
namespace {

// The integrated variables: XE, XEDOT, ZE, ZEDOT, THETR.
constexpr int n_vars = 5;
using Vec = std::array<double, n_vars>;

// Absolute error floors (times the tolerance): 1 ft, 1 ft/s, 1 ft, 1 ft/s, 1 rad.
constexpr Vec error_scale = {1.0, 1.0, 1.0, 1.0, 1.0};
constexpr double max_step_s = 2.0;
constexpr double min_step_s = 1e-10;
constexpr int max_event_iterations = 100;

// Dormand & Prince (1980), RK5(4)7M.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
// b (fifth order) minus b* (fourth order).
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;

Vec state_of(const FlightState& s) { return {s.xe_ft, s.xe_dot, s.ze_ft, s.ze_dot, s.theta_rad}; }

// GINTG's per-pass set-up and AEQFM at (y, t): the rates of the variables
// the segment integrates (the others stay put).
Vec rates(const Model& m, FlightState& s, const Vec& y, double t) {
  s.xe_ft = y[0];
  s.xe_dot = y[1];
  s.ze_ft = y[2];
  s.ze_dot = y[3];
  s.theta_rad = y[4];
  s.time_s = t;
  // Airborne (the climb to the screen, the flare) nothing touches the ground.
  evaluate_at_state(m, s, s.integrate == Integrate::with_height ? EomMode::given_alpha_gamma : EomMode::ground);
  const bool height = s.integrate == Integrate::with_height;
  const bool attitude = s.integrate != Integrate::speed_distance;
  return {s.xe_dot - s.headwind_fps, s.ax_fps2, height ? s.ze_dot : 0.0, height ? s.az_fps2 : 0.0,
          attitude ? s.pitch_rate_rps : 0.0};
}

double event_value(const Model& m, FlightState& s, const Event& e, const Vec& y, double t) {
  switch (e.kind) {
    case Event::Kind::none: return 1.0;
    case Event::Kind::airspeed_falls_to: return std::hypot(y[1], y[3]) - e.speed_fps;
    case Event::Kind::airspeed_rises_to: return e.speed_fps - std::hypot(y[1], y[3]);
    case Event::Kind::attitude_falls_to_zero: return y[4] - ((y[1] == 0.0) ? 0.0 : std::atan(y[3] / y[1]));
    case Event::Kind::ground_speed_falls_to_zero: return y[1] - s.headwind_fps;
    case Event::Kind::normal_load_vanishes:
      rates(m, s, y, t);
      return -s.excess_lift_lb;
    case Event::Kind::height_rises_to: return e.value - y[2];
    case Event::Kind::height_falls_to_zero: return y[2];
    case Event::Kind::sink_rate_falls_to: return -y[3] - e.value;
    case Event::Kind::flare_ends: return std::min(y[2], -y[3] - e.value);
  }
  return 1.0;
}

template <typename F>
Vec combine(const Vec& y, F&& f) {
  Vec out;
  for (int i = 0; i < n_vars; ++i) out[i] = y[i] + f(i);
  return out;
}

struct Trial {
  Vec y;             // fifth-order solution at t + h
  Vec k7;            // the rates there (the next step's first stage)
  double error = 0;  // scaled error norm; <= 1 accepts the step
};

// With `estimate_error` false only the solution is formed (the event
// search's trials need nothing else).
Trial dormand_prince(const Model& m, FlightState& s, const Vec& y, const Vec& k1, double t, double h,
                     bool estimate_error = true) {
  const Vec k2 = rates(m, s, combine(y, [&](int i) { return h * a21 * k1[i]; }), t + c2 * h);
  const Vec k3 = rates(m, s, combine(y, [&](int i) { return h * (a31 * k1[i] + a32 * k2[i]); }), t + c3 * h);
  const Vec k4 = rates(m, s, combine(y, [&](int i) { return h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]); }),
                       t + c4 * h);
  const Vec k5 = rates(
      m, s, combine(y, [&](int i) { return h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]); }),
      t + c5 * h);
  const Vec k6 = rates(m, s, combine(y, [&](int i) {
                         return h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
                       }),
                       t + h);
  Trial out;
  out.y = combine(y, [&](int i) { return h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]); });
  if (!estimate_error) return out;
  out.k7 = rates(m, s, out.y, t + h);
  const double tolerance = m.numerics.tolerance;
  for (int i = 0; i < n_vars; ++i) {
    const double estimate =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * out.k7[i]);
    const double scale = tolerance * (error_scale[i] + std::max(std::abs(y[i]), std::abs(out.y[i])));
    const double ratio = std::abs(estimate) / scale;
    out.error = std::isnan(ratio) ? std::numeric_limits<double>::infinity() : std::max(out.error, ratio);
  }
  return out;
}

bool finite(const Vec& y) {
  return std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); });
}

// The event lies inside the accepted step (y, t) -> t + h: find the step
// length that lands on it by the Illinois variant of regula falsi, each trial
// a Dormand-Prince step from the step's start. Returns the trial on the far
// side of the event (its function <= 0) nearest to it.
double locate(const Model& m, FlightState& s, const Event& e, const Vec& y, const Vec& k1, double t, double h,
              double g_start, double g_end, Vec& y_event) {
  double a = 0.0, ga = g_start, b = h, gb = g_end;
  double tau_event = h;
  int retained = 0;  // +1: a kept last time, -1: b kept
  for (int i = 0; i < max_event_iterations && std::abs(b - a) > 1e-12 * std::max(1.0, std::abs(h)); ++i) {
    double tau = (a * gb - b * ga) / (gb - ga);
    if (!(std::min(a, b) < tau && tau < std::max(a, b))) tau = 0.5 * (a + b);
    const Vec y_tau = dormand_prince(m, s, y, k1, t, tau, false).y;
    const double g = event_value(m, s, e, y_tau, t + tau);
    if (g <= 0.0) {
      b = tau;
      gb = g;
      tau_event = tau;
      y_event = y_tau;
      if (retained == 1) ga *= 0.5;
      retained = 1;
      if (g == 0.0) break;
    } else {
      a = tau;
      ga = g;
      if (retained == -1) gb *= 0.5;
      retained = -1;
    }
  }
  return tau_event;
}

}  // namespace

double event_value_at(const Model& m, FlightState& s, const Event& e) {
  return event_value(m, s, e, state_of(s), s.time_s);
}

Advance advance_adaptive(const Model& m, FlightState& s, const Event& event, double time_limit_s,
                         StepObserver& observer) {
  const double direction = s.step_s < 0.0 ? -1.0 : 1.0;
  double h = s.step_s;
  double t = s.time_s;
  Vec y = state_of(s);
  Vec k1 = rates(m, s, y, t);
  double g = event_value(m, s, event, y, t);
  if (event.kind != Event::Kind::none && g <= 0.0) return Advance::event;  // already there
  for (;;) {
    const double proposed = h;
    const bool to_limit = (t + h - time_limit_s) * direction >= 0.0;
    if (to_limit) h = time_limit_s - t;
    const Trial trial = dormand_prince(m, s, y, k1, t, h);
    if (!finite(trial.y) || !(trial.error <= 1.0)) {
      const double shrink = finite(trial.y) ? std::max(0.2, 0.9 * std::pow(trial.error, -0.2)) : 0.25;
      h = (to_limit ? h : proposed) * shrink;
      if (std::abs(h) < min_step_s) {
        rates(m, s, y, t);
        return Advance::non_finite;
      }
      continue;
    }
    const double g_end = event_value(m, s, event, trial.y, t + h);
    if (event.kind != Event::Kind::none && g_end <= 0.0 && g > 0.0) {
      Vec y_event = trial.y;
      const double tau = locate(m, s, event, y, k1, t, h, g, g_end, y_event);
      rates(m, s, y_event, t + tau);
      s.step_s = proposed;
      observer.accepted_step();
      return Advance::event;
    }
    y = trial.y;
    k1 = trial.k7;
    g = g_end;
    t = to_limit ? time_limit_s : t + h;
    s.time_s = t;  // the trial's last stage left the state and forces at its end
    const double grow = trial.error > 0.0 ? std::min(5.0, 0.9 * std::pow(trial.error, -0.2)) : 5.0;
    const double next = std::clamp(std::abs((to_limit ? proposed : h) * grow), min_step_s, max_step_s);
    h = direction * next;
    if (!observer.accepted_step()) return Advance::step_limit;
    if (to_limit) {
      s.step_s = h;
      return Advance::time_limit;
    }
  }
}

}  // namespace milstol::detail
