#pragma once
// Planner analyses built on the solver: the heaviest weight a runway takes,
// how the field length moves with each condition, and chart curves. Every
// figure comes from solver runs (no formula stands in for the solver); each
// call is self-contained like the solver's.
#include <optional>
#include <string>
#include <vector>

#include "milstol/solver.hpp"
#include "milstol/told.hpp"

namespace milstol {

// ---- Field-length-limited weight ------------------------------------------

// What a candidate weight must satisfy. A takeoff fits when the run balances
// (balanced or balanced_at_vmcg), its balanced field length is within the
// runway available and, when given, its engine-out climb rate at liftoff is
// at least min_climb_rate_fpm. A landing fits when the run ends `ok` and its
// total distance is within the landing distance available.
// With declared distances on conditions.runway (TORA for the takeoff, LDA
// for the landing), give distance_available_ft as 0: the declared distances
// are the limits (under far-25 the takeoff must fit TORA, TODA and ASDA at
// some V1 and meet the second-segment gradient; the landing's required
// distance must fit LDA). A crosswind beyond the aircraft's limit fits no
// weight.
struct WeightLimitQuery {
  Conditions conditions;           // weight_lb is ignored: it is what is sought
  double distance_available_ft = 0;  // the runway's length for the field length, or the landing distance available
  double min_weight_lb = 0, max_weight_lb = 0;  // the aircraft's valid range, searched
  std::optional<double> min_climb_rate_fpm;      // takeoff only
  double weight_tolerance_lb = 1.0;              // the search stops when the bracket is this narrow
};

enum class WeightLimitStatus {
  found,              // the limit lies inside the range: `binding` says what limits it
  max_weight_fits,    // the whole range fits: the range's upper end binds
  none_fits,          // not even min_weight_lb fits: `binding` says why
  deadline_exceeded,  // the compute deadline ended the search: weight_lb is the best known so far
};

// What stops a heavier weight. `field_length` and `climb_rate` are the
// query's limits; the others name the solver status that the next heavier
// weight ran into (a solver limit such as the liftoff alpha or the balance).
enum class BindingConstraint {
  field_length,          // balanced field (or landing distance) reaches the distance available
  climb_rate,            // engine-out climb rate at liftoff falls below the minimum
  max_weight,            // the top of the searched range
  solver_status,         // the heavier weight has no valid solution: see binding_status
  // The declared distances and the civil rules.
  takeoff_run_available,               // TORA: the takeoff run (far-25), the field length (milstol-1973)
  takeoff_distance_available,          // TODA (far-25)
  accelerate_stop_distance_available,  // ASDA (far-25)
  climb_gradient,                      // the second-segment gradient, or no engine-out climb to the screen (far-25)
  landing_distance_available,          // LDA: the required landing distance (far-25), the landing distance (milstol-1973)
  crosswind,                           // beyond the aircraft's crosswind limit, at any weight
  // The TOLD card.
  decision_speed,                      // no S1: max(VMCG, minimum go) passes min(refusal, VR, brake energy)
};

// What every weight limit answers; each phase adds its run at the weight.
struct WeightLimitFigures {
  WeightLimitStatus status = WeightLimitStatus::found;
  BindingConstraint binding = BindingConstraint::field_length;
  // Every limit that binds: `binding` first, then each other distance
  // within 1 ft of its available one at weight_lb (a balanced V1 binds the
  // takeoff distance and the accelerate-stop distance together).
  std::vector<BindingConstraint> binding_limits;
  std::string binding_status;   // with solver_status (or none_fits): the status that stopped it
  double weight_lb = 0;          // the heaviest weight that fits (0 with none_fits)
  double next_weight_lb = 0;     // the lightest weight known not to fit (bracket's other end)
  double next_distance_ft = 0;   // its balanced field length (0 when it had no solution)
  // True when the field length jumps between the two ends of the final
  // bracket by more than `jump_threshold_ft` (a 1% raise of the liftoff speed,
  // or a change of balancing iteration count), so no weight puts the field
  // within a foot of the runway.
  bool distance_jumps = false;
  int solver_runs = 0;
};

struct TakeoffWeightLimit : WeightLimitFigures {
  std::optional<TakeoffResult> result;  // the run at weight_lb (absent with none_fits)
};

struct LandingWeightLimit : WeightLimitFigures {
  std::optional<LandingResult> result;
};

inline constexpr double jump_threshold_ft = 5.0;

// Throws InvalidInput for a bad query (range empty, distance not positive).
TakeoffWeightLimit takeoff_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query,
                                        const TakeoffRules& rules, const SolveOptions& options = {});
LandingWeightLimit landing_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query,
                                        const LandingRules& rules, const SolveOptions& options = {});

// The heaviest weight for which the TOLD card has a decision speed S1 on the
// runway of query.conditions (its TORA declared; distance_available_ft 0):
// binding decision_speed, with the bounds that meet there. The probes and
// the card at weight_lb carry no landing (rules.landing is not used);
// next_distance_ft is the critical field length at next_weight_lb. With
// min_climb_rate_fpm, the card's engine-out climb rate at liftoff must
// reach it too (climb_rate).
struct ToldWeightLimit : WeightLimitFigures {
  std::optional<ToldCard> result;  // the card at weight_lb (solver_runs counts cards)
  // With decision_speed binding: what sets S1's lower and upper bounds at weight_lb.
  std::optional<LowerBound> lower_bound;
  std::optional<UpperBound> upper_bound;
};

ToldWeightLimit told_weight_limit(const Aircraft& aircraft, const WeightLimitQuery& query, const ToldRules& rules,
                                  const SolveOptions& options = {});

// ---- Sensitivities ---------------------------------------------------------

// The steps of the central differences (docs/method.md justifies them: large
// against the solver's own noise, small against the curvature).
struct SensitivitySteps {
  double weight_lb = 1000.0;
  double altitude_ft = 500.0;
  double temperature_F = 5.0;
  double headwind_kt = 2.0;
  double slope_percent = 0.5;  // with a runway
  double wind_kt = 2.0;        // with a reported wind: its speed
};

// central:  (f(x+h) - f(x-h)) / 2h, the default.
// forward:  one-sided, looking up from x. Second order, (-3f(x) + 4f(x+h) -
//           f(x+2h)) / 2h, near a zero headwind or at the bottom of the valid
//           range (looking down, with a negative step, at its top); first
//           order, (f(x+h) - f(x)) / h, when a discrete change lies between
//           x-h and x (spans_jump, jump_ft and note say so).
// backward: first order, (f(x) - f(x-h)) / h, when a discrete change lies
//           between x and x+h.
// comparison: not a derivative, the difference between two runs (the
//           surface: the reported one against the same runway dry).
enum class DifferenceScheme { central, forward, backward, comparison };

struct Sensitivity {
  // "weight", "runway_altitude", "temperature", and "headwind" or, with a
  // reported wind, "wind_speed" in its place; with a runway also
  // "runway_slope" and, with a surface report, "surface".
  std::string variable;
  std::string unit;                // "ft per 1000 lb", "ft per 1000 ft", "ft per deg F", "ft per kt",
                                   // "ft per percent", "ft against dry"
  double value = 0;                // in `unit`
  double step = 0;                 // in the variable's own unit (lb, ft, deg F, kt); negative when
                                   // the second-order forward difference looks down (at the top
                                   // of the valid range); positive with the backward scheme
  DifferenceScheme scheme = DifferenceScheme::central;
  bool valid = false;              // every run it needed gave a solution
  // The runs within the step differ in a discrete choice (liftoff or
  // approach speed raises, the stall or VMCA setting VLOF, balance status,
  // glide slope reset). When the central difference spans one and exactly
  // one side shares the base run's choices, `value` is the first-order
  // difference on that side (scheme forward or backward) and `jump_ft` the
  // size of the change; when both sides differ, `valid` is false. When a
  // second-order forward difference spans one it is only flagged (its value
  // spans the jump, and jump_ft stays 0).
  bool spans_jump = false;
  // The field length's change across the located discrete change, in the
  // direction of increasing variable, beyond what the reported slope
  // accounts for: f(x+h) - (f(x) + slope h) for a change above x,
  // f(x) - (f(x-h) + slope h) for one below. 0 when none was located.
  double jump_ft = 0;
  std::string note;                // why it is not valid, or what jump it spans
};

struct SensitivityReport {
  double base_value_ft = 0;        // balanced field length, or total landing distance
  bool base_valid = false;
  std::string base_status;
  std::vector<Sensitivity> sensitivities;  // in the order above
  int solver_runs = 0;
};

// Temperature: the runs use a user temperature of the day's temperature at
// the runway altitude plus and minus the step (the day's own temperature is
// the base point; a standard or MIL day is held at its lapse otherwise).
SensitivityReport takeoff_sensitivities(const Aircraft& aircraft, const Conditions& conditions,
                                        const TakeoffRules& rules, const SolveOptions& options = {},
                                        const SensitivitySteps& steps = {});
SensitivityReport landing_sensitivities(const Aircraft& aircraft, const Conditions& conditions,
                                        const LandingRules& rules, const SolveOptions& options = {},
                                        const SensitivitySteps& steps = {});

// ---- Chart data ------------------------------------------------------------

struct ChartRequest {
  std::vector<double> weights_lb;
  std::vector<double> runway_altitudes_ft;
  std::vector<AtmosphereSpec> atmospheres;  // the "temperatures" of the chart
  double headwind_kt = 0;
  std::optional<Runway> runway = std::nullopt;  // every point's (Conditions::runway)
  std::optional<Wind> wind = std::nullopt;      // every point's (Conditions::wind)
  // When given, or declared on the runway (TORA, LDA; then not given here):
  // the field-limited weight at every altitude x atmosphere.
  std::optional<double> takeoff_distance_available_ft, landing_distance_available_ft;
  double min_weight_lb = 0, max_weight_lb = 0;  // the weight-limit search range
};

struct ChartPoint {
  double weight_lb = 0;
  std::optional<TakeoffResult> takeoff;  // summary only (no history)
  std::optional<LandingResult> landing;
};

struct ChartCurve {
  double runway_altitude_ft = 0;
  AtmosphereSpec atmosphere;
  std::vector<ChartPoint> points;                      // one per weight, in request order
  std::optional<TakeoffWeightLimit> takeoff_limit;     // when a distance available was given
  std::optional<LandingWeightLimit> landing_limit;
};

// Curves for every altitude x atmosphere (altitude outer), takeoff and/or
// landing as the rules given say.
std::vector<ChartCurve> chart_curves(const Aircraft& aircraft, const ChartRequest& request,
                                     const TakeoffRules* takeoff_rules, const LandingRules* landing_rules,
                                     const SolveOptions& options = {});

const char* to_string(WeightLimitStatus s);
const char* to_string(BindingConstraint b);
const char* to_string(DifferenceScheme s);

}  // namespace milstol
