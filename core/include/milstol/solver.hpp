#pragma once
// The public entry points of the solver. Each call is self-contained: it
// carries its own state, so concurrent calls never share anything and a result
// never depends on what ran before.
#include <chrono>
#include <optional>

#include "milstol/aircraft.hpp"
#include "milstol/conditions.hpp"
#include "milstol/results.hpp"

namespace milstol {

// Caps that end a run with a status instead of letting it wander. The 1973
// program had only the 20-iteration balance cap, the 33-evaluation trim cap and
// the 10/15-step stall iterations; the others are ours (docs/method.md).
struct SolverLimits {
  int max_steps_per_segment = 20000;
  int max_liftoff_speed_raises = 200;
  int max_rotation_speed_corrections = 100;
  int max_approach_speed_raises = 200;
  size_t max_history_rows = 50000;  // beyond it the history is cut, with a warning
};

// How the equations are integrated. `faithful` is the 1973 program: Gill's
// method at the listing's fixed steps, events by linear interpolation, the
// balance closed to 2 ft. `converged` integrates the same equations with an
// adaptive, error-controlled Dormand-Prince 5(4) method, finds every event
// (V1, VR, liftoff, nosedown, stop and the timed switches) by root finding on
// the integrated state, tightens the trims, and closes the balance to 0.01 ft
// (docs/method.md, "Converged accuracy").
enum class Accuracy { faithful, converged };

struct AccuracyOptions {
  Accuracy mode = Accuracy::faithful;
  double tolerance = 1e-8;  // converged only: relative local error per step
  bool operator==(const AccuracyOptions&) const = default;
};

// Throws InvalidInput ("tolerance") unless 1e-12 <= tolerance <= 1e-3.
void validate(const AccuracyOptions& accuracy);

struct SolveOptions {
  bool record_history = false;
  SolverLimits limits;
  std::optional<std::chrono::steady_clock::time_point> deadline;
  AccuracyOptions accuracy;
};

TakeoffResult solve_takeoff(const Aircraft& aircraft, const Conditions& conditions,
                            const TakeoffRules& rules, const SolveOptions& options = {});

LandingResult solve_landing(const Aircraft& aircraft, const Conditions& conditions,
                            const LandingRules& rules, const SolveOptions& options = {});

// No grid call: a grid of cases (the 1973 executive's matrix of weights by
// runway altitudes) is a loop over these two, and its one home is the
// service's (api/src/grid_cases.cpp), which adds the result cache, the
// request's deadline and the threads.

}  // namespace milstol
