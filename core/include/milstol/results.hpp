#pragma once
// What a run returns: summary figures, structured warnings, a status, and
// (when asked) every printed condition and integration step.
#include <optional>
#include <string>
#include <vector>

#include "milstol/rule_set.hpp"
#include "milstol/runway.hpp"

namespace milstol {

enum class Severity { info, warning, error };

struct Warning {
  std::string code;     // stable, e.g. "VLO_INCREASED"
  Severity severity = Severity::info;
  std::string message;  // the 1973 program's words where it printed any
};

// One row of Tables 4-8/4-9: a reported condition or an integration step.
struct HistoryRow {
  int segment = 0;          // the listing's ISEG (1-11); ours: 20-24 the takeoff pieces
                            // (core/src/takeoff_segments.hpp), 30-33 the far-25 landing's glide,
                            // flare, nose lowering and roll
  int iteration = 0;        // balancing iteration (takeoff); 0 for the landing
  bool integration_step = false;
  double altitude_ft = 0, flap_deg = 0, weight_lb = 0, airspeed_kt = 0;
  double rate_of_climb_fpm = 0, theta_deg = 0, normal_accel_fps2 = 0, cl = 0;
  double lift_lb = 0, thrust_lb = 0, time_s = 0, distance_ft = 0, height_ft = 0;
  double gamma_deg = 0, alpha_deg = 0, theta_dot_dps = 0, tangential_accel_fps2 = 0;
  double cd = 0, drag_lb = 0, thrust_alpha_deg = 0, throttle = 0;
};

// What the runway and environment inputs came to (present when any was
// given, or a rule set other than milstol-1973).
struct RunwayReport {
  double pressure_altitude_ft = 0;   // of the runway, as the run used it
  double temperature_F = 0;          // at the runway
  double slope_percent = 0;
  std::optional<WindComponents> wind = std::nullopt;  // the reported wind's components, unfactored
  double headwind_used_kt = 0;       // along the runway after the rule set's wind factors
  bool headwind_is_true = false;     // true knots (from a wind) or equivalent knots (headwind_kt)
  std::optional<double> crosswind_limit_kt = std::nullopt;  // the aircraft's
  // The larger of the steady and gust crosswinds against the limit.
  std::optional<bool> crosswind_within_limit = std::nullopt;
  std::string braking_source;        // rules, explicit, rcam N, rcr N, dry, wet (FAR 25.109(c))
  double braking_friction = 0;       // the constant; with the wet curve, its dry cap
  bool wet_braking_curve = false;    // FAR 25.109(c): the coefficient falls with ground speed
  double tire_pressure_psi = 0, antiskid_efficiency = 0;  // with the wet curve
  bool wet = false;                  // not dry, for the rules
  std::optional<double> takeoff_run_available_ft = std::nullopt, takeoff_distance_available_ft = std::nullopt,
                        accelerate_stop_distance_available_ft = std::nullopt,
                        landing_distance_available_ft = std::nullopt;
};

// A point of the takeoff path past liftoff.
struct ScreenPoint {
  double height_ft = 0;               // above the runway surface
  double distance_ft = 0;             // from brake release, along the runway
  double time_s = 0;                  // from brake release
  double airspeed_kt = 0;             // true airspeed (V2 achieved, at the screen)
  double climb_gradient_percent = 0;  // the flight path's, in the air mass, above the horizon
};

// One takeoff from brake release past liftoff to the screen height, engine
// out from V1 or with all engines (docs/method.md, "Past liftoff").
struct TakeoffPath {
  bool engine_out = true;
  bool reached_screen = false;  // false: the climb did not reach the screen (a warning says why)
  double v1_kt = 0;             // the engine failure speed (0 with all engines)
  double vr_kt = 0;
  double liftoff_speed_kt = 0, liftoff_distance_ft = 0, liftoff_time_s = 0;
  double climb_attitude_deg = 0;  // the attitude the pitch law holds, above the horizon
  ScreenPoint screen;             // at the screen height
  // With a screen below 35 ft (far-25 on a wet runway): the 35 ft point,
  // where FAR 25.107 reads V2.
  std::optional<ScreenPoint> at_35_ft = std::nullopt;
};

// A required distance against its declared one.
struct DistanceCheck {
  double required_ft = 0;
  double available_ft = 0;
  bool fits = false;  // required <= available
};

// Where the far-25 V1 came to rest: inside its bounds, or at one of them.
enum class V1Bound { none, vmcg, vr };

// The engine failure speeds at which the takeoff fits the declared
// distances: ASD <= ASDA, TOD <= TODA and TOR <= TORA all hold.
struct V1Range {
  bool exists = false;
  double lowest_kt = 0, highest_kt = 0;
  std::string lowest_set_by;   // "vmcg", "takeoff_distance", "takeoff_run"
  std::string highest_set_by;  // "vr", "accelerate_stop"
};

struct ClimbGradientCheck {
  double speed_kt = 0;  // V2
  double gradient_percent = 0, required_percent = 0;
  bool meets = false;
};

struct SpeedMarginCheck {
  double speed_kt = 0;                  // V2, or VREF
  double reference_stall_speed_kt = 0;  // VSR: the power-off 1 g stall speed (FAR 25.103)
  double stall_margin = 0;              // 1.13 (V2), 1.23 (VREF)
  double vmc_kt = 0, vmc_margin = 0;    // VMCA and 1.10 (V2)
  double minimum_kt = 0;
  bool meets_stall_margin = false, meets_vmc_margin = false;
};

// FAR 25.109, 25.111, 25.113, 25.121 at the chosen V1 (docs/method.md, "far-25").
struct Far25Takeoff {
  V1Choice v1_choice = V1Choice::balanced;
  double v1_kt = 0;
  V1Bound v1_bound = V1Bound::none;
  double balanced_v1_kt = 0, balanced_field_length_ft = 0;
  V1Bound balanced_v1_bound = V1Bound::none;
  double screen_height_ft = 0;
  bool reverse_thrust_credited = false;
  double v1_credit_ft = 0;  // 2 s at V1, in each accelerate-stop distance
  double accelerate_stop_engine_out_ft = 0, accelerate_stop_all_engines_ft = 0, accelerate_stop_distance_ft = 0;
  double stop_engine_out_ft = 0, stop_all_engines_ft = 0;  // V1 to rest
  double takeoff_distance_engine_out_ft = 0;
  double takeoff_distance_all_engines_ft = 0;  // 1.15 x the all-engines distance
  double takeoff_distance_ft = 0;
  double takeoff_run_engine_out_ft = 0, takeoff_run_all_engines_ft = 0, takeoff_run_ft = 0;  // = TOD without a clearway
  // On a wet runway: the dry runway's takeoff distance (at its own V1), a
  // floor of this one (FAR 25.113(b)(1)); the stops above are at least the
  // dry runway's at the same V1 (25.109(b)(1)).
  std::optional<double> dry_runway_takeoff_distance_ft = std::nullopt;
  std::optional<V1Range> v1_range = std::nullopt;  // with declared distances
  // Against TORA, TODA and ASDA at the chosen V1, when declared.
  std::optional<DistanceCheck> takeoff_run = std::nullopt, takeoff_distance = std::nullopt,
                               accelerate_stop = std::nullopt;
  bool fits_declared_distances = false;  // some V1 fits all three: the V1 range exists
  // The V1 at which the largest excess over TORA, TODA and ASDA is least,
  // with the three excesses there (all <= 0: the takeoff fits): what the
  // weight limit steps on and names as binding.
  struct DeclaredFit {
    double v1_kt = 0;
    double takeoff_run_excess_ft = 0, takeoff_distance_excess_ft = 0, accelerate_stop_excess_ft = 0;
  };
  std::optional<DeclaredFit> declared_fit = std::nullopt;
  ClimbGradientCheck second_segment;  // FAR 25.121(b)
  SpeedMarginCheck v2;                // FAR 25.107(b), (c)
};

// The far-25 landing: 14 CFR 25.125 from the screen height, with the
// operating factors of 14 CFR 121.195(b) and (d) (docs/method.md, "far-25:
// the landing").
struct Far25Landing {
  double screen_height_ft = 0;
  bool flare = false;
  double glide_distance_ft = 0;                  // screen to the flare, or to touchdown
  double flare_distance_ft = 0, flare_time_s = 0;  // the flare's initiation to touchdown
  double touchdown_airspeed_kt = 0, touchdown_sink_rate_fps = 0;
  double landing_distance_ft = 0;      // screen to rest, on the reported surface
  double dry_landing_distance_ft = 0;  // the same runway dry (the landing distance itself when dry)
  double operating_factor = 0;         // 1 / 0.6, and 1.15 more when wet
  double required_landing_distance_ft = 0;  // dry_landing_distance_ft x operating_factor
  bool reverse_thrust_credited = false;
  std::optional<DistanceCheck> landing_distance_available = std::nullopt;  // required against LDA
  SpeedMarginCheck vref;  // the approach speed against 1.23 VSR0 and VMCL (given as vmca_kt)
};

enum class TakeoffStatus {
  balanced,                   // continued and aborted within 2 ft
  balanced_at_vmcg,           // aborted <= continued at V1 = VMCG: balanced by definition
  not_balanced,               // 21 V1 corrections without closing to 2 ft (the listing's IBAL > 20)
  liftoff_attitude_negative,  // liftoff alpha below wing incidence: no solution
  liftoff_speed_not_found,    // ground contact or VR >= V1 could not be met
  trim_failed,                // a trim could not be solved (singular derivatives)
  integration_limit,          // a segment did not reach its end within the step cap
  deadline_exceeded,          // the caller's compute deadline passed
  screen_not_reached,         // far-25: the engine-out climb does not reach the screen height
};

enum class LandingStatus {
  ok,
  nosewheel_first,           // THETA < 0 at touchdown: lands nosewheel first
  gamma_not_negative,        // no descending approach satisfies the rules
  approach_speed_not_found,  // alpha or attitude limits could not be met
  trim_failed,
  integration_limit,
  deadline_exceeded,
};

struct TakeoffResult {
  TakeoffStatus status = TakeoffStatus::balanced;
  double v1_kt = 0, vr_kt = 0, vlof_kt = 0, vstall_kt = 0, vmcg_kt = 0, vmca_kt = 0;
  double continued_distance_ft = 0, continued_time_s = 0;  // V=0 to liftoff, engine out at V1
  double aborted_distance_ft = 0, aborted_time_s = 0;      // V=0 to V1, then to stop
  double balanced_field_length_ft = 0;                     // the larger of the two
  double ground_run_to_v1_ft = 0, ground_run_to_v1_s = 0;  // SEG1, TIME1
  double v1_to_vr_ft = 0, v1_to_vr_s = 0;                  // SEG3, TIME3
  double rotation_ft = 0, rotation_s = 0;                  // SEG2, TIME2 (VR to liftoff)
  double stop_from_v1_ft = 0, stop_from_v1_s = 0;          // SEG5, TIME5
  int balance_iterations = 0;                              // IBAL
  double liftoff_alpha_deg = 0, liftoff_cl = 0, liftoff_cd = 0;
  double liftoff_speed_factor = 0;         // VLOF / VMCA (or / VSTALL when the stall governs)
  bool liftoff_speed_set_by_stall = false;  // ILOF
  double climb_rate_at_liftoff_fpm = 0;    // R/C available, one engine out
  int stall_iterations = 0;
  // What the run cost, not a result: evaluations of the equations of motion
  // (forces and accelerations at one state), each integration pass and trim
  // iteration one. For benchmarks; the wire format does not carry it.
  int equation_evaluations = 0;
  std::vector<Warning> warnings;
  std::vector<HistoryRow> history;
  std::optional<RunwayReport> runway = std::nullopt;
  // Past liftoff to the screen height: engine out at V1, and all engines.
  std::optional<TakeoffPath> engine_out_path = std::nullopt;
  std::optional<TakeoffPath> all_engines_path = std::nullopt;
  std::optional<Far25Takeoff> far25 = std::nullopt;
};

struct LandingResult {
  LandingStatus status = LandingStatus::ok;
  double approach_speed_kt = 0, stall_speed_kt = 0, approach_speed_factor = 0;  // VAPF, VSF, APV
  double glide_slope_deg = 0;
  double touchdown_alpha_deg = 0, touchdown_theta_deg = 0, touchdown_sink_rate_fpm = 0;
  double touchdown_throttle = 0;
  double obstacle_alpha_deg = 0;
  double climb_rate_available_touchdown_fpm = 0, climb_rate_available_obstacle_fpm = 0;
  double air_distance_ft = 0, air_time_s = 0;
  double nosedown_distance_ft = 0, nosedown_time_s = 0;
  double nosedown_speed_kt = 0;
  double braking_distance_ft = 0, braking_time_s = 0;  // nosedown to stop
  double ground_distance_ft = 0, ground_time_s = 0;
  double total_distance_ft = 0, total_time_s = 0;
  int stall_iterations = 0;
  int equation_evaluations = 0;  // the run's cost, as TakeoffResult's
  std::vector<Warning> warnings;
  std::vector<HistoryRow> history;
  std::optional<RunwayReport> runway = std::nullopt;
  std::optional<Far25Landing> far25 = std::nullopt;
};

const char* to_string(TakeoffStatus status);
const char* to_string(LandingStatus status);
const char* to_string(Severity severity);
const char* to_string(V1Bound bound);

}  // namespace milstol
