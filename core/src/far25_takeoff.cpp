// The far-25 takeoff: accelerate-stop (14 CFR 25.109), takeoff distance and
// run (25.113) with the engine out from V1 and with all engines, V1
// balanced or within the range the declared distances allow, VR by 25.107(e),
// the second-segment gradient (25.121(b)) and V2's margins (25.107(b), (c)).
// Built from the takeoff pieces; docs/method.md, "far-25".
#include "far25_takeoff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <deque>

#include "milstol/constants.hpp"
#include "speed_margins.hpp"
#include "speed_search.hpp"
#include "stall_speed.hpp"
#include "takeoff_segments.hpp"

namespace milstol::detail {
namespace {

using constants::degrees_per_radian;
using constants::fps_per_knot;
using constants::knots_per_fps;

constexpr double v1_credit_s = 2.0;              // 25.109(a)(1)(iii), (a)(2)(iii)
constexpr double all_engines_factor = 1.15;      // 25.113(a)(2), (c)(1)(ii), (c)(2)(ii)
constexpr double dry_screen_ft = 35.0;           // 25.113(a)
constexpr double wet_screen_ft = 15.0;           // 25.113(b)(2)
constexpr double vr_vmca_margin = 1.05;          // 25.107(e)(1)(ii)
constexpr double v2_vmca_margin = 1.10;          // 25.107(b)(2)
constexpr int max_v1_evaluations = 40;
// The V1 searches close to this (or to the converged mode's balance
// tolerance, when tighter): the weight limit fits declared distances to 1 ft.
constexpr double v1_search_tolerance_ft = 0.1;
constexpr double infinite_ft = std::numeric_limits<double>::infinity();

// 25.121(b)(1): the second segment's minimum gradient by engine count.
double second_segment_required_percent(double engine_count) {
  if (engine_count <= 2.0) return 2.4;
  if (engine_count <= 3.0) return 2.7;
  return 3.0;
}

// Everything computed at one V1.
struct Trial {
  double v1_fps = 0;
  double v1_distance_ft = 0, v1_time_s = 0, credit_ft = 0;
  double stop_engine_out_ft = 0, stop_all_engines_ft = 0;  // V1 to rest
  double stop_engine_out_s = 0;
  double asd_engine_out_ft = 0, asd_all_engines_ft = 0;
  TakeoffPath engine_out;
  double v1_to_vr_ft = 0, v1_to_vr_s = 0, rotation_ft = 0, rotation_s = 0;
  double tod_engine_out_ft = infinite_ft, tor_engine_out_ft = infinite_ft;
  double liftoff_alpha_deg = 0, liftoff_cl = 0, liftoff_cd = 0;

  double asd() const { return std::max(asd_engine_out_ft, asd_all_engines_ft); }
};

class Far25TakeoffRun : TakeoffSegments {
 public:
  Far25TakeoffRun(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& r, const SolveOptions& o)
      : TakeoffSegments(aircraft, env, r, o), wet_(env.wet), dry_braking_(env.dry_braking) {
    const DeclaredDistances none;
    const DeclaredDistances& d = env.conditions.runway ? env.conditions.runway->distances : none;
    tora_ = d.takeoff_run_available_ft;
    toda_ = d.takeoff_distance_available_ft();
    asda_ = d.accelerate_stop_distance_available_ft();
    clearway_ = d.clearway_ft > 0.0;
  }

  TakeoffResult run();
  // 25.113(b)(1): on a wet runway the takeoff distance is at least the dry runway's.
  void set_dry_runway_takeoff_distance(double distance_ft) { dry_runway_tod_ft_ = distance_ft; }
  // Without a given rotation speed: the 1973 method's VR for the same case.
  void set_default_rotation_speed(double vr_fps) { default_vr_fps_ = vr_fps; }

 private:
  void set_speeds();
  bool trial(double v1_fps, Trial& t);
  double v1_tolerance_ft() const { return std::min(model_.numerics.balance_tolerance_ft, v1_search_tolerance_ft); }
  bool stop_from(const FlightState& at_v1, Engines engines, bool reverse, double& distance_ft, double& time_s);
  // A trial's figures that the searches step on: the accelerate-stop
  // distance rises with V1, the takeoff distance and run fall.
  double tod(const Trial& t) const {
    return std::max({t.tod_engine_out_ft, tod_all_engines_ft_, dry_runway_tod_ft_});
  }
  double tor(const Trial& t) const { return std::max(t.tor_engine_out_ft, tor_all_engines_ft_); }
  double balance(const Trial& t) const { return t.asd() - tod(t); }
  double continued_excess(const Trial& t) const { return std::max(tod(t) - *toda_, tor(t) - *tora_); }
  double stop_excess(const Trial& t) const { return t.asd() - *asda_; }
  // The root in V1 of an increasing function of the trial, within [VMCG, VR].
  template <class F>
  double v1_root(F&& f, V1Bound& bound);
  const Trial& at(double v1_fps);  // a cached trial
  void v1_range();
  double chosen_v1(V1Bound& bound);
  void report(const Trial& t, double v1_fps, V1Bound bound);
  void second_segment_and_v2(const Trial& t);
  void without_a_takeoff_distance();

  bool wet_;
  double dry_braking_;
  std::optional<double> tora_, toda_, asda_;
  bool clearway_ = false;
  double vmca_fps_ = 0, vmcg_fps_ = 0, vr_fps_ = 0, vs_fps_ = 0, vsr_fps_ = 0;
  double screen_ft_ = 0;
  TakeoffPath all_engines_;
  double tod_all_engines_ft_ = 0, tor_all_engines_ft_ = 0;
  double dry_runway_tod_ft_ = 0;
  double default_vr_fps_ = 0;
  std::deque<Trial> trials_;  // references to them stay valid as they are added
  bool failed_trial_ = false;
  Far25Takeoff far_;
};

// VS (the 1973 engine-out power-on stall speed), VSR, and VR by 25.107(e).
void Far25TakeoffRun::set_speeds() {
  at_runway();
  vmca_fps_ = rules_.vmca_kt * fps_per_knot;
  vmcg_fps_ = rules_.vmcg_kt * fps_per_knot;
  vsr_fps_ = reference_stall_speed_fps(model_, s_);
  const StallSpeed stall = engine_out_stall_speed(model_, s_, {true, 10});
  out_.stall_iterations = stall.iterations;
  vs_fps_ = s_.stall_speed_fps;
  if (!stall.converged)
    log_.warn("STALL_SPEED_NOT_CONVERGED", Severity::warning,
              "the power-on stall speed iteration stopped after 10 steps");
  if (rules_.rotation_speed) {
    const RotationSpeed& vr = *rules_.rotation_speed;
    vr_fps_ = vr.reference == RotationReference::speed         ? vr.value * fps_per_knot
              : vr.reference == RotationReference::stall_speed ? vr.value * vs_fps_
                                                               : vr.value * vmca_fps_;
  } else if (default_vr_fps_ > 0.0) {
    vr_fps_ = default_vr_fps_;
  } else {
    vr_fps_ = std::max(vr_vmca_margin * vmca_fps_, vs_fps_ * std::sqrt(1.0 + rules_.liftoff_load_factor_increment));
    log_.warn("VR_FROM_FORMULA", Severity::warning,
              "the 1973 method found no rotation speed here: VR = max(1.05 VMCA, VS sqrt(1 + DGLO))");
  }
  if (vr_fps_ < vr_vmca_margin * vmca_fps_) {
    log_.warn("VR_RAISED", Severity::warning,
              "VR " + format_fixed(vr_fps_ * knots_per_fps, 2) + " KTS raised to 1.05 VMCA (FAR 25.107(e)(1)(ii))");
    vr_fps_ = vr_vmca_margin * vmca_fps_;
  }
  if (vr_fps_ < vmcg_fps_) {
    log_.warn("VR_RAISED", Severity::warning,
              "VR " + format_fixed(vr_fps_ * knots_per_fps, 2) + " KTS raised to VMCG: V1 >= VMCG and VR >= V1");
    vr_fps_ = vmcg_fps_;
  }
}

bool Far25TakeoffRun::trial(double v1_fps, Trial& t) {
  t.v1_fps = v1_fps;
  log_.set_iteration(static_cast<int>(trials_.size()) + 1);
  start_from_rest(Engines::all);
  if (!accelerate_to(v1_fps, segment::ground_run)) return false;
  const FlightState at_v1 = s_;
  t.v1_distance_ft = s_.xe_ft;
  t.v1_time_s = s_.time_s;
  t.credit_ft = v1_credit_s * ground_speed_fps();

  // Continued: the critical engine fails at V1 (VEF = V1).
  t.engine_out.v1_kt = v1_fps * knots_per_fps;
  t.engine_out.vr_kt = vr_fps_ * knots_per_fps;
  set_engines(Engines::one_out);
  if (v1_fps < vr_fps_ && !accelerate_to(vr_fps_, segment::engine_out_run)) return false;
  t.v1_to_vr_ft = s_.xe_ft - t.v1_distance_ft;
  t.v1_to_vr_s = s_.time_s - t.v1_time_s;
  const double vr_ft = s_.xe_ft, vr_s = s_.time_s;
  if (!rotate_to_liftoff()) return false;
  t.rotation_ft = s_.xe_ft - vr_ft;
  t.rotation_s = s_.time_s - vr_s;
  t.liftoff_alpha_deg = s_.alpha_rad * degrees_per_radian;
  t.liftoff_cl = s_.cl;
  t.liftoff_cd = s_.cd;
  if (climb_path(screen_ft_, true, t.engine_out)) {
    t.tod_engine_out_ft = t.engine_out.screen.distance_ft;
    // 25.113(c)(1)(i): to midway between liftoff and 35 ft; (c)(2)(i) wet: to 15 ft.
    const double lof = t.engine_out.liftoff_distance_ft;
    t.tor_engine_out_ft = !clearway_ ? t.tod_engine_out_ft
                          : wet_     ? t.tod_engine_out_ft
                                     : lof + 0.5 * (t.tod_engine_out_ft - lof);
  }

  // Accelerate-stop, each way: reverse thrust credited only off a dry
  // runway (25.109(f)); on a wet one, at least the dry runway's (25.109(b)(1)).
  for (const Engines engines : {Engines::one_out, Engines::all}) {
    double stop_ft = 0, stop_s = 0;
    if (!stop_from(at_v1, engines, wet_, stop_ft, stop_s)) return false;
    if (wet_) {
      const Braking reported = model_.braking;
      model_.braking = Braking{dry_braking_};
      double dry_ft = 0, dry_s = 0;
      const bool ok = stop_from(at_v1, engines, false, dry_ft, dry_s);
      model_.braking = reported;
      if (!ok) return false;
      if (dry_ft > stop_ft) {
        stop_ft = dry_ft;
        stop_s = dry_s;
      }
    }
    (engines == Engines::one_out ? t.stop_engine_out_ft : t.stop_all_engines_ft) = stop_ft;
    (engines == Engines::one_out ? t.asd_engine_out_ft : t.asd_all_engines_ft) =
        t.v1_distance_ft + stop_ft + t.credit_ft;
    if (engines == Engines::one_out) t.stop_engine_out_s = stop_s;
  }
  return true;
}

bool Far25TakeoffRun::stop_from(const FlightState& at_v1, Engines engines, bool reverse, double& distance_ft,
                                double& time_s) {
  s_ = at_v1;
  set_engines(engines);
  if (!stop({rules_.reaction_time_s, rules_.braking_delay_s, reverse})) return false;
  distance_ft = s_.xe_ft - at_v1.xe_ft;
  time_s = s_.time_s - at_v1.time_s;
  return true;
}

const Trial& Far25TakeoffRun::at(double v1_fps) {
  for (const Trial& t : trials_)
    if (t.v1_fps == v1_fps) return t;
  Trial t;
  if (!trial(v1_fps, t)) failed_trial_ = true;
  trials_.push_back(t);
  return trials_.back();
}

template <class F>
double Far25TakeoffRun::v1_root(F&& f, V1Bound& bound) {
  const double f_lo = f(at(vmcg_fps_));
  if (failed_trial_) return vmcg_fps_;
  if (f_lo >= 0.0) {
    bound = V1Bound::vmcg;
    return vmcg_fps_;
  }
  const double f_hi = f(at(vr_fps_));
  if (failed_trial_) return vr_fps_;
  if (f_hi <= 0.0) {
    bound = V1Bound::vr;
    return vr_fps_;
  }
  bound = V1Bound::none;
  const SpeedRoot root = increasing_root([&](double v1) { return failed_trial_ ? 0.0 : f(at(v1)); }, vmcg_fps_,
                                         f_lo, vr_fps_, f_hi, v1_tolerance_ft(),
                                         max_v1_evaluations);
  return root.speed_fps;
}

// The V1s within which ASD <= ASDA, TOD <= TODA and TOR <= TORA hold, and
// the V1 that balances the largest excesses (the weight limit's measure).
void Far25TakeoffRun::v1_range() {
  V1Range range;
  V1Bound low_bound = V1Bound::none, high_bound = V1Bound::none, fit_bound = V1Bound::none;
  // The continued excess falls with V1: its root, looked for as that of its negative.
  const double low = v1_root([&](const Trial& t) { return -continued_excess(t); }, low_bound);
  const double high = v1_root([&](const Trial& t) { return stop_excess(t); }, high_bound);
  if (failed_trial_) return;
  const bool low_ok = continued_excess(at(low)) <= v1_tolerance_ft();
  const bool high_ok = stop_excess(at(high)) <= v1_tolerance_ft();
  range.lowest_kt = low * knots_per_fps;
  range.highest_kt = high * knots_per_fps;
  range.lowest_set_by = low_bound == V1Bound::vmcg ? "vmcg"
                        : tod(at(low)) - *toda_ >= tor(at(low)) - *tora_ ? "takeoff_distance"
                                                                         : "takeoff_run";
  range.highest_set_by = high_bound == V1Bound::vr ? "vr" : "accelerate_stop";
  range.exists = low_ok && high_ok && low <= high;
  far_.v1_range = range;
  const double fit = v1_root([&](const Trial& t) { return stop_excess(t) - continued_excess(t); }, fit_bound);
  if (failed_trial_) return;
  const Trial& t = at(fit);
  far_.declared_fit = Far25Takeoff::DeclaredFit{fit * knots_per_fps, tor(t) - *tora_, tod(t) - *toda_,
                                                stop_excess(t)};
}

double Far25TakeoffRun::chosen_v1(V1Bound& bound) {
  const V1Selection& v = rules_.v1;
  bound = V1Bound::none;
  if (v.choice == V1Choice::given) {
    double v1 = v.speed_kt * fps_per_knot;
    if (v1 < vmcg_fps_ || v1 > vr_fps_) {
      bound = v1 < vmcg_fps_ ? V1Bound::vmcg : V1Bound::vr;
      v1 = std::clamp(v1, vmcg_fps_, vr_fps_);
      log_.warn("V1_LIMITED", Severity::warning,
                "the given V1 is outside VMCG to VR (FAR 25.107(a)(2), (e)(1)(i)): " +
                    format_fixed(v1 * knots_per_fps, 2) + " KTS used");
    }
    return v1;
  }
  if (v.choice == V1Choice::balanced || !far_.v1_range) {
    if (v.choice != V1Choice::balanced)
      log_.warn("V1_RANGE_UNDEFINED", Severity::warning,
                "no declared takeoff run available: the lowest and highest V1 are undefined, the balanced V1 is used");
    bound = far_.balanced_v1_bound;
    return far_.balanced_v1_kt * fps_per_knot;
  }
  const V1Range& r = *far_.v1_range;
  if (!r.exists) {
    log_.warn("V1_RANGE_EMPTY", Severity::warning,
              "no V1 fits the declared distances: the balanced V1 is reported");
    bound = far_.balanced_v1_bound;
    return far_.balanced_v1_kt * fps_per_knot;
  }
  const double v1 = (v.choice == V1Choice::lowest ? r.lowest_kt : r.highest_kt) * fps_per_knot;
  if (v1 <= vmcg_fps_) bound = V1Bound::vmcg;
  if (v1 >= vr_fps_) bound = V1Bound::vr;
  return v1;
}

void Far25TakeoffRun::second_segment_and_v2(const Trial& t) {
  const TakeoffPath& eo = t.engine_out;
  // V2 is read at 35 ft; a path that does not get there is climbed (or not) at its liftoff speed.
  const double v2_kt = !eo.reached_screen ? eo.liftoff_speed_kt
                       : eo.at_35_ft      ? eo.at_35_ft->airspeed_kt
                                          : eo.screen.airspeed_kt;
  ClimbGradientCheck& climb = far_.second_segment;
  climb.speed_kt = v2_kt;
  climb.required_percent = second_segment_required_percent(model_.aircraft.definition().propulsion.engine_count);
  // Steady at V2 with the engine out, takeoff thrust and flaps, in the air
  // (25.121(b)); and, as the 1973 output has it, at the liftoff speed.
  at_runway();
  set_engines(Engines::one_out);
  s_.throttle = 1.0;
  s_.theta_rad = 0.0;
  const FlightState at_v2 = steady_climb(v2_kt * fps_per_knot);
  const FlightState at_liftoff = steady_climb(eo.liftoff_speed_kt * fps_per_knot);
  if (at_v2.trim_singular || at_liftoff.trim_singular)
    log_.warn("TRIM_SINGULAR", Severity::warning, "the steady engine-out climb has no trim: its gradient is not known");
  climb.gradient_percent = 100.0 * std::tan(at_v2.gamma_rad);
  climb.meets = eo.reached_screen && !at_v2.trim_singular && climb.gradient_percent >= climb.required_percent;
  out_.climb_rate_at_liftoff_fpm = 60.0 * at_liftoff.airspeed_fps * std::sin(at_liftoff.gamma_rad);
  far_.v2 = speed_margins(v2_kt, vsr_fps_ * knots_per_fps, rules_.v2_stall_margin, rules_.vmca_kt, v2_vmca_margin);
}

void Far25TakeoffRun::report(const Trial& t, double v1_fps, V1Bound bound) {
  far_.v1_choice = rules_.v1.choice;
  far_.v1_kt = v1_fps * knots_per_fps;
  far_.v1_bound = bound;
  far_.screen_height_ft = screen_ft_;
  far_.reverse_thrust_credited = wet_;
  far_.v1_credit_ft = t.credit_ft;
  far_.accelerate_stop_engine_out_ft = t.asd_engine_out_ft;
  far_.accelerate_stop_all_engines_ft = t.asd_all_engines_ft;
  far_.accelerate_stop_distance_ft = t.asd();
  far_.stop_engine_out_ft = t.stop_engine_out_ft;
  far_.stop_all_engines_ft = t.stop_all_engines_ft;
  far_.takeoff_distance_engine_out_ft = t.tod_engine_out_ft;
  far_.takeoff_distance_all_engines_ft = tod_all_engines_ft_;
  far_.takeoff_distance_ft = tod(t);
  far_.takeoff_run_engine_out_ft = t.tor_engine_out_ft;
  far_.takeoff_run_all_engines_ft = tor_all_engines_ft_;
  far_.takeoff_run_ft = tor(t);
  if (tora_) {
    far_.takeoff_run = DistanceCheck{tor(t), *tora_, tor(t) <= *tora_};
    far_.takeoff_distance = DistanceCheck{tod(t), *toda_, tod(t) <= *toda_};
    far_.accelerate_stop = DistanceCheck{t.asd(), *asda_, t.asd() <= *asda_};
    far_.fits_declared_distances = far_.v1_range && far_.v1_range->exists;
    const bool chosen_fits = far_.takeoff_run->fits && far_.takeoff_distance->fits && far_.accelerate_stop->fits;
    if (far_.fits_declared_distances && !chosen_fits)
      log_.warn("V1_OUTSIDE_RANGE", Severity::warning,
                "the takeoff fits the declared distances for V1 from " + format_fixed(far_.v1_range->lowest_kt, 2) +
                    " to " + format_fixed(far_.v1_range->highest_kt, 2) + " KTS, not at the " +
                    to_string(rules_.v1.choice) + " V1 of " + format_fixed(far_.v1_kt, 2) + " KTS");
  }
  second_segment_and_v2(t);

  out_.v1_kt = far_.v1_kt;
  out_.vr_kt = vr_fps_ * knots_per_fps;
  out_.vlof_kt = t.engine_out.liftoff_speed_kt;
  out_.vstall_kt = vs_fps_ * knots_per_fps;
  out_.vmcg_kt = rules_.vmcg_kt;
  out_.vmca_kt = rules_.vmca_kt;
  out_.continued_distance_ft = t.engine_out.liftoff_distance_ft;
  out_.continued_time_s = t.engine_out.liftoff_time_s;
  out_.aborted_distance_ft = t.asd();
  out_.aborted_time_s = t.v1_time_s + t.stop_engine_out_s;
  out_.balanced_field_length_ft = std::max(tod(t), t.asd());
  out_.ground_run_to_v1_ft = t.v1_distance_ft;
  out_.ground_run_to_v1_s = t.v1_time_s;
  out_.v1_to_vr_ft = t.v1_to_vr_ft;
  out_.v1_to_vr_s = t.v1_to_vr_s;
  out_.rotation_ft = t.rotation_ft;
  out_.rotation_s = t.rotation_s;
  out_.stop_from_v1_ft = t.stop_engine_out_ft;
  out_.balance_iterations = static_cast<int>(trials_.size());
  out_.liftoff_alpha_deg = t.liftoff_alpha_deg;
  out_.liftoff_cl = t.liftoff_cl;
  out_.liftoff_cd = t.liftoff_cd;
  out_.liftoff_speed_set_by_stall = vmca_fps_ * vr_vmca_margin < vs_fps_ * std::sqrt(1.0 + rules_.liftoff_load_factor_increment);
  out_.liftoff_speed_factor = out_.liftoff_speed_set_by_stall || vmca_fps_ <= 0.0
                                  ? out_.vlof_kt / out_.vstall_kt
                                  : out_.vlof_kt / rules_.vmca_kt;
  out_.engine_out_path = t.engine_out;
  out_.all_engines_path = all_engines_;
  out_.status = !t.engine_out.reached_screen       ? TakeoffStatus::screen_not_reached
                : bound == V1Bound::vmcg           ? TakeoffStatus::balanced_at_vmcg
                                                   : TakeoffStatus::balanced;
  if (bound == V1Bound::vr)
    log_.warn("V1_AT_VR", Severity::info, "V1 is held at VR (FAR 25.107(e)(1)(i)): the takeoff distance governs");
  if (out_.status == TakeoffStatus::screen_not_reached)
    log_.warn("NO_FAR25_TAKEOFF", Severity::error,
              "with the engine out from V1 the takeoff does not reach the screen height: no far-25 takeoff");
  if (!t.engine_out.reached_screen) without_a_takeoff_distance();
  out_.far25 = far_;
}

// Without the engine-out path to the screen there is no takeoff distance:
// its figures are reported as 0 (the status says why) and nothing fits.
void Far25TakeoffRun::without_a_takeoff_distance() {
  far_.takeoff_distance_engine_out_ft = far_.takeoff_distance_ft = 0.0;
  far_.takeoff_run_engine_out_ft = far_.takeoff_run_ft = 0.0;
  if (!std::isfinite(far_.balanced_field_length_ft)) far_.balanced_field_length_ft = 0.0;
  if (far_.takeoff_run) far_.takeoff_run = DistanceCheck{0.0, far_.takeoff_run->available_ft, false};
  if (far_.takeoff_distance) far_.takeoff_distance = DistanceCheck{0.0, far_.takeoff_distance->available_ft, false};
  far_.fits_declared_distances = false;
  far_.declared_fit.reset();
  out_.balanced_field_length_ft = 0.0;
}

TakeoffResult Far25TakeoffRun::run() {
  set_speeds();
  screen_ft_ = rules_.screen_height_ft.value_or(wet_ ? wet_screen_ft : dry_screen_ft);
  if (!all_engines_path(vr_fps_, dry_screen_ft, all_engines_)) {
    if (!all_engines_.reached_screen && out_.status != TakeoffStatus::integration_limit)
      out_.status = TakeoffStatus::screen_not_reached;
    out_.all_engines_path = all_engines_;
    return finished();
  }
  tod_all_engines_ft_ = all_engines_factor * all_engines_.screen.distance_ft;
  const double lof = all_engines_.liftoff_distance_ft;
  tor_all_engines_ft_ = clearway_ ? all_engines_factor * (lof + 0.5 * (all_engines_.screen.distance_ft - lof))
                                  : tod_all_engines_ft_;
  far_.balanced_v1_kt = v1_root([&](const Trial& t) { return balance(t); }, far_.balanced_v1_bound) * knots_per_fps;
  if (failed_trial_) return finished();
  far_.balanced_field_length_ft = std::max(tod(at(far_.balanced_v1_kt * fps_per_knot)),
                                           at(far_.balanced_v1_kt * fps_per_knot).asd());
  if (tora_) v1_range();
  if (failed_trial_) return finished();
  V1Bound bound = V1Bound::none;
  const double v1 = chosen_v1(bound);
  const Trial& t = at(v1);
  if (failed_trial_) return finished();
  report(t, v1, bound);
  return finished();
}

}  // namespace

namespace {

// One far-25 solution on `env`, its VR (when not given) the 1973 method's:
// the speed from which the nose, at the rotation rate, reaches at VLOF the
// liftoff attitude the 1973 rules found (raising VLOF while the attitude
// exceeds the ground-contact angle).
TakeoffResult solve_on(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                       const SolveOptions& options, std::optional<double> dry_runway_tod_ft, int& evaluations) {
  Far25TakeoffRun run(aircraft, env, rules, options);
  if (!rules.rotation_speed) {
    TakeoffRules method_1973 = rules;
    method_1973.standard = RuleSet::milstol_1973;
    method_1973.screen_height_ft.reset();
    method_1973.v1 = {};
    SolveOptions quiet = options;
    quiet.record_history = false;
    const TakeoffResult m = solve_1973_takeoff(aircraft, env, method_1973, quiet);
    evaluations += m.equation_evaluations;
    if (m.status == TakeoffStatus::balanced || m.status == TakeoffStatus::balanced_at_vmcg)
      run.set_default_rotation_speed(m.vr_kt * fps_per_knot);
  }
  if (dry_runway_tod_ft) run.set_dry_runway_takeoff_distance(*dry_runway_tod_ft);
  TakeoffResult out = run.run();
  out.equation_evaluations += evaluations;
  return out;
}

}  // namespace

TakeoffResult solve_far25_takeoff(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                                  const SolveOptions& options) {
  int evaluations = 0;
  if (!env.wet) return solve_on(aircraft, env, rules, options, std::nullopt, evaluations);
  // 25.113(b)(1): the dry runway's takeoff distance, at the dry runway's own V1.
  SolveOptions quiet = options;
  quiet.record_history = false;
  const TakeoffResult dry = solve_on(aircraft, dry_runway(env), rules, quiet, std::nullopt, evaluations);
  evaluations = dry.equation_evaluations;
  TakeoffResult out = solve_on(aircraft, env, rules, options,
                               dry.far25 ? std::optional(dry.far25->takeoff_distance_ft) : std::nullopt, evaluations);
  if (out.far25 && dry.far25) out.far25->dry_runway_takeoff_distance_ft = dry.far25->takeoff_distance_ft;
  return out;
}

}  // namespace milstol::detail
