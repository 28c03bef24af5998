#pragma once
// The far-25 takeoff (docs/method.md, "far-25: the takeoff").
#include "environment.hpp"
#include "milstol/solver.hpp"

namespace milstol::detail {

// The 1973 method's takeoff (takeoff.cpp), for far-25's default VR.
TakeoffResult solve_1973_takeoff(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                                 const SolveOptions& options);

TakeoffResult solve_far25_takeoff(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                                  const SolveOptions& options);

}  // namespace milstol::detail
