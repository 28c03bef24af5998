// The solver's costs: a whole takeoff and landing (with their equation-of-
// motion evaluations and the time per evaluation), and the table lookups.
// Public API only.
#include <benchmark/benchmark.h>

#include "milstol/planner.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

const Aircraft& sample() {
  static const auto aircraft = Aircraft::build(reference::sample_aircraft());
  return *aircraft;
}

// Runs `solve` (a takeoff or a landing) and reports its equation-of-motion
// evaluations and the time per evaluation: the run's whole time over them.
template <typename Solve>
void solve_counted(benchmark::State& state, Solve solve) {
  int evaluations = 0;
  for (auto _ : state) {
    const auto result = solve();
    benchmark::DoNotOptimize(result.status);
    evaluations = result.equation_evaluations;
  }
  state.counters["evaluations"] = evaluations;
  state.counters["time_per_evaluation"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

SolveOptions with_history() {
  SolveOptions o;
  o.record_history = true;
  return o;
}

SolveOptions converged() {
  SolveOptions o;
  o.accuracy.mode = Accuracy::converged;  // the default tolerance, 1e-8
  return o;
}

void SampleTakeoff(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  solve_counted(state, [&] { return solve_takeoff(sample(), c, r); });
}
BENCHMARK(SampleTakeoff)->Unit(benchmark::kMicrosecond);

void SampleTakeoffWithHistory(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  const SolveOptions o = with_history();
  solve_counted(state, [&] { return solve_takeoff(sample(), c, r, o); });
}
BENCHMARK(SampleTakeoffWithHistory)->Unit(benchmark::kMicrosecond);

void SampleLanding(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const LandingRules r = reference::sample_landing_rules();
  solve_counted(state, [&] { return solve_landing(sample(), c, r); });
}
BENCHMARK(SampleLanding)->Unit(benchmark::kMicrosecond);

void SampleTakeoffConverged(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  const SolveOptions o = converged();
  solve_counted(state, [&] { return solve_takeoff(sample(), c, r, o); });
}
BENCHMARK(SampleTakeoffConverged)->Unit(benchmark::kMicrosecond);

void SampleLandingConverged(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const LandingRules r = reference::sample_landing_rules();
  const SolveOptions o = converged();
  solve_counted(state, [&] { return solve_landing(sample(), c, r, o); });
}
BENCHMARK(SampleLandingConverged)->Unit(benchmark::kMicrosecond);

// The planner analyses on the sample: each is a number of solver runs.
void SampleTakeoffWeightLimit(benchmark::State& state) {
  WeightLimitQuery q;
  q.conditions = reference::sample_conditions();
  q.distance_available_ft = 2500;
  q.min_weight_lb = 100000;
  q.max_weight_lb = 200000;
  const TakeoffRules r = reference::sample_takeoff_rules();
  int runs = 0;
  for (auto _ : state) runs = takeoff_weight_limit(sample(), q, r).solver_runs;
  state.counters["solver_runs"] = runs;
}
BENCHMARK(SampleTakeoffWeightLimit)->Unit(benchmark::kMillisecond);

void SampleTakeoffSensitivities(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  int runs = 0;
  for (auto _ : state) runs = takeoff_sensitivities(sample(), c, r).solver_runs;
  state.counters["solver_runs"] = runs;
}
BENCHMARK(SampleTakeoffSensitivities)->Unit(benchmark::kMillisecond);

void AeroTableLookup(benchmark::State& state) {
  const AeroTable& t = sample().aero_table();
  const Stencil flap = t.flap_stencil(25.0);
  double alpha = 7.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t.lookup(alpha, 1.7, flap));
    alpha = alpha > 20.0 ? 7.3 : alpha + 0.37;
  }
}
BENCHMARK(AeroTableLookup)->Unit(benchmark::kNanosecond);

void Atmosphere(benchmark::State& state) {
  double h = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(atmosphere(h, {DayType::hot}));
    h = h > 10000.0 ? 0.0 : h + 123.0;
  }
}
BENCHMARK(Atmosphere)->Unit(benchmark::kNanosecond);

}  // namespace
