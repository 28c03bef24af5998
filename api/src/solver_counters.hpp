#pragma once
// How many runs the service has made and how they ended, for /metrics.
#include <atomic>

#include "milstol/api/wire.hpp"
#include "milstol/results.hpp"

namespace milstol::api {

struct SolverCounters {
  std::atomic<unsigned long long> solves_takeoff{0}, solves_landing{0}, balance_iterations{0}, stall_iterations{0},
      not_converged{0};

  void count(const TakeoffResult& t);
  void count(const LandingResult& l);
  // The runs of an analysis, whose results the core keeps to itself.
  void count_runs(Phase phase, int runs);
};

}  // namespace milstol::api
