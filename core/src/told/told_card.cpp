// The TOLD card: the 1973 balanced field (the critical field length), the
// decision speeds on the declared runway, the all-engines and engine-out
// takeoffs, and the landing (docs/method.md, "TOLD").
#include <algorithm>
#include <cmath>

#include "environment.hpp"
#include "milstol/constants.hpp"
#include "milstol/errors.hpp"
#include "milstol/told.hpp"
#include "told/told_landing.hpp"
#include "told/told_speeds.hpp"

namespace milstol {
namespace {

using namespace detail;
using constants::fps_per_knot;
using constants::knots_per_fps;

CardSpeed speed(double kt, CardRounding rounding) { return {kt, card_speed_kt(kt, rounding)}; }
CardDistance distance(double ft) { return {ft, card_distance_ft(ft)}; }

bool balanced(TakeoffStatus s) { return s == TakeoffStatus::balanced || s == TakeoffStatus::balanced_at_vmcg; }

// The runway the card is computed for: TORA, TODA and ASDA.
struct Declared {
  double tora_ft = 0, toda_ft = 0, asda_ft = 0;
};

Declared declared(const Conditions& c) {
  const DeclaredDistances& d = c.runway->distances;
  return {*d.takeoff_run_available_ft, *d.takeoff_distance_available_ft(), *d.accelerate_stop_distance_available_ft()};
}

// The 1973 balanced-field figures of the card.
void balanced_field(const TakeoffResult& r, double tora_ft, ToldTakeoff& t) {
  t.status = r.status;
  t.vmcg = speed(r.vmcg_kt, CardRounding::up);
  t.vmca = speed(r.vmca_kt, CardRounding::up);
  t.critical_engine_failure_speed = speed(r.v1_kt, CardRounding::nearest);
  t.rotation_speed = speed(r.vr_kt, CardRounding::nearest);
  t.liftoff_speed = speed(r.vlof_kt, CardRounding::nearest);
  t.critical_field_length = distance(r.balanced_field_length_ft);
  t.critical_field_length_check = {r.balanced_field_length_ft, tora_ft, r.balanced_field_length_ft <= tora_ft};
  // The 1973 run's engine-out rate of climb at liftoff, as a gradient.
  EngineOutClimb& climb = t.engine_out_climb;
  climb.speed_kt = r.vlof_kt;
  climb.climb_rate_fpm = r.climb_rate_at_liftoff_fpm;
  const double sin_gamma = std::clamp(r.climb_rate_at_liftoff_fpm / (60.0 * r.vlof_kt * fps_per_knot), -1.0, 1.0);
  climb.gradient_percent = 100.0 * std::tan(std::asin(sin_gamma));
  climb.climbs = climb.gradient_percent > 0.0;
}

std::optional<double> go_speed_kt(const MinimumGoSpeed& go) {
  if (go.status == GoStatus::found || go.status == GoStatus::from_brake_release) return go.speed.kt;
  return std::nullopt;
}

std::optional<double> brake_energy_kt(const BrakeEnergySpeed& b) {
  if (b.status == BrakeEnergyStatus::not_given) return std::nullopt;
  return b.speed.kt;
}

class TakeoffCard {
 public:
  TakeoffCard(ToldRuns& runs, const TakeoffResult& cfl, const ToldRules& rules, const BrakesAndTires& limits,
              const Declared& runway)
      : runs_(runs), cfl_(cfl), rules_(rules), limits_(limits), runway_(runway) {}

  // False when a run failed (the runs' result says why).
  bool fill(ToldTakeoff& t) {
    const double vr_fps = cfl_.vr_kt * fps_per_knot, vlof_fps = cfl_.vlof_kt * fps_per_knot;
    t.screen_height_ft = rules_.takeoff.screen_height_ft.value_or(military_screen_height_ft);
    const std::optional<double> go_screen = rules_.go_to_screen ? std::optional(t.screen_height_ft) : std::nullopt;
    t.refusal = refusal_speed(runs_, runway_.asda_ft, vlof_fps);
    t.minimum_go = minimum_go_speed(runs_, go_screen ? runway_.toda_ft : runway_.tora_ft, vr_fps, go_screen);
    if (limits_.brake_energy_limit_ft_lb)
      t.brake_energy = brake_energy_speed(runs_, *limits_.brake_energy_limit_ft_lb, *limits_.braked_wheels, vlof_fps,
                                          cfl_.vmcg_kt * fps_per_knot);
    if (runs_.failed()) return false;
    t.decision = decision_speed(cfl_.vmcg_kt, go_speed_kt(t.minimum_go), t.refusal.speed.kt, cfl_.vr_kt,
                                brake_energy_kt(t.brake_energy));
    if (!all_engines(t, vr_fps) || !at_decision_speed(t, vr_fps)) return false;
    tire_speed(t);
    return true;
  }

 private:
  bool all_engines(ToldTakeoff& t, double vr_fps) {
    const std::optional<TakeoffPath> path = runs_.all_engines(vr_fps, t.screen_height_ft);
    if (!path) return false;
    t.all_engines_ground_run = distance(path->liftoff_distance_ft);
    t.all_engines_reached_screen = path->reached_screen;
    if (path->reached_screen) {
      t.all_engines_to_screen = distance(path->screen.distance_ft);
      t.climb_out_speed = speed(path->screen.airspeed_kt, CardRounding::nearest);
    }
    highest_liftoff_kt_ = std::max(highest_liftoff_kt_, path->liftoff_speed_kt);
    return true;
  }

  // The acceleration check before S1, and the engine-out takeoff from S1.
  bool at_decision_speed(ToldTakeoff& t, double vr_fps) {
    if (t.decision.status != DecisionStatus::exists) return true;
    const double check_kt = acceleration_check_speed_kt(t.decision.s1.kt);
    if (check_kt * fps_per_knot > runs_.start_airspeed_fps()) {
      const std::optional<Reach> at = runs_.reach(check_kt * fps_per_knot);
      if (!at) return false;
      t.acceleration_check = AccelerationCheck{check_kt, distance(at->distance_ft), at->time_s};
    }
    const std::optional<TakeoffPath> path = runs_.go_from(t.decision.s1.kt * fps_per_knot, vr_fps, t.screen_height_ft);
    if (!path) return false;
    t.engine_out_to_liftoff = distance(path->liftoff_distance_ft);
    if (path->reached_screen) t.reference_zero = distance(path->screen.distance_ft);
    highest_liftoff_kt_ = std::max(highest_liftoff_kt_, path->liftoff_speed_kt);
    return true;
  }

  // The tires against the highest liftoff ground speed of the card's takeoffs.
  void tire_speed(ToldTakeoff& t) const {
    if (!limits_.tire_speed_limit_kt) return;
    const double ground_kt = std::max(highest_liftoff_kt_, cfl_.vlof_kt) - runs_.headwind_fps() * knots_per_fps;
    t.tire_speed = TireSpeedCheck{ground_kt, *limits_.tire_speed_limit_kt, ground_kt <= *limits_.tire_speed_limit_kt};
  }

  ToldRuns& runs_;
  const TakeoffResult& cfl_;
  const ToldRules& rules_;
  const BrakesAndTires& limits_;
  const Declared& runway_;
  double highest_liftoff_kt_ = 0;  // the highest liftoff airspeed so far (the headwind is taken off last)
};

// Each warning code once, info messages (the balancing iteration's) left out.
void keep_warnings(const std::vector<Warning>& from, std::vector<Warning>& to) {
  for (const Warning& w : from) {
    if (w.severity == Severity::info) continue;
    const bool known = std::any_of(to.begin(), to.end(), [&](const Warning& k) { return k.code == w.code; });
    if (!known) to.push_back(w);
  }
}

ToldStatus failed_status(TakeoffStatus s) {
  return s == TakeoffStatus::deadline_exceeded ? ToldStatus::deadline_exceeded : ToldStatus::takeoff_not_solved;
}

}  // namespace

ToldCard solve_told(const Aircraft& aircraft, const Conditions& conditions, const ToldRules& rules,
                    const SolveOptions& options) {
  validate(conditions);
  if (!conditions.runway || !conditions.runway->distances.takeoff_run_available_ft)
    throw InvalidInput("runway/distances/takeoff_run_available_ft", "is needed for a TOLD card (the runway it is for)");
  validate(rules);
  validate(options.accuracy);

  ToldCard card;
  card.weight_lb = conditions.weight_lb;
  SolveOptions quiet = options;
  quiet.record_history = false;
  TakeoffRules takeoff = rules.takeoff;
  takeoff.screen_height_ft.reset();  // the card flies its own paths to the screen
  const TakeoffResult cfl = solve_takeoff(aircraft, conditions, takeoff, quiet);
  card.equation_evaluations += cfl.equation_evaluations;
  card.runway = cfl.runway;
  keep_warnings(cfl.warnings, card.warnings);
  if (rules.landing) {
    Conditions at_landing = conditions;
    at_landing.weight_lb = rules.landing_weight_lb.value_or(conditions.weight_lb);
    const LandingResult landing = solve_landing(aircraft, at_landing, *rules.landing, quiet);
    card.equation_evaluations += landing.equation_evaluations;
    keep_warnings(landing.warnings, card.warnings);
    card.landing = landing_card(landing, at_landing);
  }

  const Declared runway = declared(conditions);
  balanced_field(cfl, runway.tora_ft, card.takeoff);
  if (!balanced(cfl.status)) {
    card.status = failed_status(cfl.status);
    return card;
  }
  const RunEnvironment env =
      resolve_environment(aircraft, conditions, RuleSet::milstol_1973, takeoff.wind_factors, takeoff.braking_friction);
  ToldRuns runs(aircraft, env, takeoff, quiet);
  const BrakesAndTires limits = aircraft.definition().brakes_and_tires.value_or(BrakesAndTires{});
  const bool filled = TakeoffCard(runs, cfl, rules, limits, runway).fill(card.takeoff);
  const TakeoffResult& r = runs.result();
  card.equation_evaluations += r.equation_evaluations;
  keep_warnings(r.warnings, card.warnings);
  if (!filled) card.status = failed_status(r.status);
  else card.status = card.takeoff.decision.status == DecisionStatus::exists ? ToldStatus::ok
                                                                             : ToldStatus::no_decision_speed;
  return card;
}

}  // namespace milstol
