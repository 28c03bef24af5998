#include "solver_counters.hpp"

namespace milstol::api {

void SolverCounters::count(const TakeoffResult& t) {
  ++solves_takeoff;
  balance_iterations += static_cast<unsigned long long>(t.balance_iterations);
  stall_iterations += static_cast<unsigned long long>(t.stall_iterations);
  if (t.status != TakeoffStatus::balanced && t.status != TakeoffStatus::balanced_at_vmcg) ++not_converged;
}

void SolverCounters::count(const LandingResult& l) {
  ++solves_landing;
  stall_iterations += static_cast<unsigned long long>(l.stall_iterations);
  if (l.status != LandingStatus::ok) ++not_converged;
}

void SolverCounters::count_runs(Phase phase, int runs) {
  (phase == Phase::takeoff ? solves_takeoff : solves_landing) += static_cast<unsigned long long>(runs);
}

}  // namespace milstol::api
