#pragma once
// The military takeoff and landing data (TOLD) card: for one aircraft,
// weight, runway and day, the speeds and distances that decide go or no-go
// (critical field length, refusal speed, minimum go speed, decision speed
// S1, acceleration check, brake-energy speed, tire speed), the takeoff and
// climb-out speeds, and the landing. Every figure is given as computed and,
// for speeds and distances, as the card prints it. docs/method.md, "TOLD",
// defines each figure and gives its source.
#include <optional>
#include <string>
#include <vector>

#include "milstol/solver.hpp"

namespace milstol {

// What a card is computed under. Both rule sets must be milstol-1973 (the
// military set: the balanced field to liftoff, the abort procedure of the
// rules). Field paths of InvalidInput: "takeoff_rules/...",
// "landing_rules/...", "landing_weight_lb".
struct ToldRules {
  // screen_height_ft: the screen of the distance to it (reference zero);
  // absent, the military 50 ft.
  TakeoffRules takeoff;
  std::optional<LandingRules> landing = std::nullopt;  // absent: a takeoff card only
  std::optional<double> landing_weight_lb = std::nullopt;  // default: the takeoff weight
  // The minimum go speed to the screen height within the takeoff distance
  // available (TORA + clearway), instead of to liftoff within TORA.
  bool go_to_screen = false;
};

inline constexpr double military_screen_height_ft = 50.0;

// ---- card rounding -----------------------------------------------------------

// Which way a figure is rounded on the card: a limit toward its safe side.
enum class CardRounding {
  down,     // highest speeds allowed (refusal, brake energy, S1): whole knots down
  up,       // lowest speeds allowed (minimum go, approach): whole knots up
  nearest,  // reference speeds (rotation, liftoff, climb-out): the nearest whole knot
};

// A speed as the card prints it: whole knots rounded the given way (a value
// within 1e-6 kt of a whole knot is that knot).
double card_speed_kt(double speed_kt, CardRounding rounding);
// A distance as the card prints it: up to the next 10 ft (within 1e-6 ft of
// a multiple of 10, that multiple).
double card_distance_ft(double distance_ft);
// The acceleration check speed for a decision speed: at least 10 kt below
// it, rounded down to a whole 5 kt (0 when that leaves nothing).
double acceleration_check_speed_kt(double decision_speed_kt);

struct CardSpeed {
  double kt = 0;       // as computed
  double card_kt = 0;  // as printed
};

struct CardDistance {
  double ft = 0;
  double card_ft = 0;
};

// ---- the decision speeds ------------------------------------------------------

enum class RefusalStatus {
  found,                // the highest speed from which the stop fits
  above_liftoff_speed,  // the stop fits even from the liftoff speed: the speed is VLOF
};

struct RefusalSpeed {
  RefusalStatus status = RefusalStatus::found;
  CardSpeed speed;                        // rounded down
  double accelerate_stop_distance_ft = 0;  // from brake release to rest, at the speed
  double available_ft = 0;                // ASDA (TORA + stopway)
  double stop_time_s = 0;                 // from the speed to rest
};

enum class GoStatus {
  found,               // the lowest failure speed from which the go fits
  from_brake_release,  // the go fits with the engine failed at brake release: the speed is the one there
  above_rotation_speed,  // it does not fit even with the failure at VR: no speed
  screen_not_reached,  // to the screen: the engine-out climb does not get there: no speed
};

struct MinimumGoSpeed {
  GoStatus status = GoStatus::found;
  CardSpeed speed;             // rounded up; with no speed, VR (the status says so)
  double go_distance_ft = 0;   // brake release to liftoff (or to the screen), at the speed
  double available_ft = 0;     // TORA, or TODA to the screen
  bool to_screen = false;
};

enum class BrakeEnergyStatus {
  found,                // the highest abort speed whose brake energy is within the limit
  above_liftoff_speed,  // within it even from the liftoff speed: the speed is VLOF
  not_given,            // the aircraft gives no brake energy limit: no speed
};

struct BrakeEnergySpeed {
  BrakeEnergyStatus status = BrakeEnergyStatus::not_given;
  CardSpeed speed;                    // rounded down
  double energy_per_brake_ft_lb = 0;  // absorbed by each brake in the abort from the speed
  double limit_per_brake_ft_lb = 0;
  int braked_wheels = 0;
  double energy_at_vmcg_per_brake_ft_lb = 0;  // the same for an abort from VMCG
};

enum class DecisionStatus {
  exists,       // max(VMCG, minimum go) <= min(refusal, VR, brake energy)
  none,         // the lower bound exceeds the upper: shortfall_kt says by how much
  no_go_speed,  // no failure speed up to VR lets the go fit: the lower bound is VR
                // at least, and shortfall_kt (max(VMCG, VR) - upper) a least value
};
enum class LowerBound { vmcg, minimum_go_speed };
enum class UpperBound { refusal_speed, rotation_speed, brake_energy_speed };

struct DecisionSpeed {
  DecisionStatus status = DecisionStatus::none;
  CardSpeed s1;         // the upper bound, rounded down (0 when none exists)
  CardSpeed lower;      // max(VMCG, minimum go speed), rounded up
  CardSpeed upper;      // min(refusal, VR, brake-energy speed), rounded down
  LowerBound lower_set_by = LowerBound::vmcg;
  UpperBound upper_set_by = UpperBound::refusal_speed;
  double shortfall_kt = 0;  // lower - upper without an S1, else 0
};

// S1's bounds and status from the speeds that set them (kt): no minimum go
// speed means none up to VR; no brake-energy speed, no brake limit.
DecisionSpeed decision_speed(double vmcg_kt, std::optional<double> minimum_go_kt, double refusal_kt,
                             double rotation_kt, std::optional<double> brake_energy_kt);

struct AccelerationCheck {
  double speed_kt = 0;       // acceleration_check_speed_kt(S1): already a card figure
  CardDistance distance;     // from brake release, all engines: rounded up
  double time_s = 0;
};

struct TireSpeedCheck {
  double ground_speed_kt = 0;  // the highest liftoff ground speed (engine out and all engines)
  double limit_kt = 0;
  bool within = false;
};

struct EngineOutClimb {
  double speed_kt = 0;          // the liftoff speed VLOF
  double gradient_percent = 0;  // steady, critical engine out, takeoff thrust and flaps
  double climb_rate_fpm = 0;
  bool climbs = false;          // gradient > 0
};

// ---- the card ---------------------------------------------------------------

struct ToldTakeoff {
  TakeoffStatus status = TakeoffStatus::balanced;  // the 1973 balanced-field run's
  CardSpeed vmcg, vmca;
  CardSpeed critical_engine_failure_speed;  // the CFL's V1 (balanced), nearest
  CardSpeed rotation_speed;                 // VR, nearest
  CardSpeed liftoff_speed;                  // VLOF (takeoff speed), engine out, nearest
  CardSpeed climb_out_speed;                // at the screen, all engines, nearest
  CardDistance critical_field_length;       // rounded up
  DistanceCheck critical_field_length_check;  // against TORA
  RefusalSpeed refusal;
  MinimumGoSpeed minimum_go;
  BrakeEnergySpeed brake_energy;
  DecisionSpeed decision;
  std::optional<AccelerationCheck> acceleration_check;  // with an S1
  std::optional<TireSpeedCheck> tire_speed;             // with the aircraft's tire limit
  EngineOutClimb engine_out_climb;
  double screen_height_ft = military_screen_height_ft;
  // All engines from brake release: the ground run to liftoff and the
  // distance to the screen height.
  CardDistance all_engines_ground_run, all_engines_to_screen;
  bool all_engines_reached_screen = false;
  // The engine failing at S1 (with one): the go to liftoff, and reference
  // zero, the point below the aircraft at the screen height (absent when
  // the engine-out climb does not get there).
  std::optional<CardDistance> engine_out_to_liftoff;
  std::optional<CardDistance> reference_zero;
};

struct ToldLanding {
  LandingStatus status = LandingStatus::ok;
  double weight_lb = 0;
  CardSpeed approach_speed;   // rounded up
  CardSpeed touchdown_speed;  // the 1973 landing has no flare: the approach speed, nearest
  CardDistance air_distance, ground_distance, total_distance;  // from the 50 ft obstacle (rules), rounded up
  DistanceCheck total_check;  // against LDA, or TORA when no LDA is declared
  bool against_declared_lda = false;
  // Engine-out climb rate available at the obstacle and at touchdown: the
  // go-around reference (the rules define no landing refusal speed).
  double go_around_climb_rate_obstacle_fpm = 0, go_around_climb_rate_touchdown_fpm = 0;
};

enum class ToldStatus {
  ok,                  // every takeoff figure computed, and an S1 exists
  no_decision_speed,   // computed, but no S1: takeoff.decision.shortfall_kt
  takeoff_not_solved,  // the balanced-field run or a TOLD run failed: the warnings say why
  deadline_exceeded,
};

struct ToldCard {
  ToldStatus status = ToldStatus::ok;
  double weight_lb = 0;
  ToldTakeoff takeoff;
  std::optional<ToldLanding> landing;  // with landing rules
  std::optional<RunwayReport> runway;
  std::vector<Warning> warnings;
  int equation_evaluations = 0;  // the cost, as the solver results'
};

// Throws InvalidInput for rules a card cannot be computed under.
void validate(const ToldRules& rules);

// The card for `conditions` (which must declare the runway's TORA:
// "runway/distances/takeoff_run_available_ft"). Bad inputs throw
// InvalidInput; a run that fails says so in the status. The card carries
// no time history (options.record_history is not used); the deadline and
// the accuracy mode apply to every run of it.
ToldCard solve_told(const Aircraft& aircraft, const Conditions& conditions, const ToldRules& rules,
                    const SolveOptions& options = {});

const char* to_string(RefusalStatus s);
const char* to_string(GoStatus s);
const char* to_string(BrakeEnergyStatus s);
const char* to_string(DecisionStatus s);
const char* to_string(LowerBound b);
const char* to_string(UpperBound b);
const char* to_string(ToldStatus s);

}  // namespace milstol
