// The solver's costs: a whole takeoff and landing, and the pieces every
// integration step repeats.
#include <benchmark/benchmark.h>

#include "equations_of_motion.hpp"
#include "flight_state.hpp"
#include "milstol/analyses.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

const Aircraft& sample() {
  static const auto aircraft = Aircraft::build(reference::sample_aircraft());
  return *aircraft;
}

void SampleTakeoff(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  for (auto _ : state) benchmark::DoNotOptimize(solve_takeoff(sample(), c, r).balanced_field_length_ft);
}
BENCHMARK(SampleTakeoff)->Unit(benchmark::kMicrosecond);

void SampleTakeoffWithHistory(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  SolveOptions o;
  o.record_history = true;
  for (auto _ : state) benchmark::DoNotOptimize(solve_takeoff(sample(), c, r, o).history.size());
}
BENCHMARK(SampleTakeoffWithHistory)->Unit(benchmark::kMicrosecond);

void SampleLanding(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const LandingRules r = reference::sample_landing_rules();
  for (auto _ : state) benchmark::DoNotOptimize(solve_landing(sample(), c, r).total_distance_ft);
}
BENCHMARK(SampleLanding)->Unit(benchmark::kMicrosecond);

SolveOptions converged() {
  SolveOptions o;
  o.accuracy.mode = Accuracy::converged;  // the default tolerance, 1e-8
  return o;
}

void SampleTakeoffConverged(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules r = reference::sample_takeoff_rules();
  const SolveOptions o = converged();
  for (auto _ : state) benchmark::DoNotOptimize(solve_takeoff(sample(), c, r, o).balanced_field_length_ft);
}
BENCHMARK(SampleTakeoffConverged)->Unit(benchmark::kMicrosecond);

void SampleLandingConverged(benchmark::State& state) {
  const Conditions c = reference::sample_conditions();
  const LandingRules r = reference::sample_landing_rules();
  const SolveOptions o = converged();
  for (auto _ : state) benchmark::DoNotOptimize(solve_landing(sample(), c, r, o).total_distance_ft);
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

void EquationsOfMotionOnTheGround(benchmark::State& state) {
  const detail::Model m(sample(), sample().definition().takeoff_limits, 25.0, {DayType::hot});
  detail::FlightState s;
  detail::set_altitude(m, s, 2500.0);
  s.weight_lb = 135000;
  s.engines_operating = 3;
  s.engine_mode = 2;
  s.throttle = 1.0;
  s.friction = 0.1;
  s.airspeed_fps = 140.0;
  s.qs_lb = detail::half_rho_s(m, s) * 140.0 * 140.0;
  for (auto _ : state) {
    detail::equations_of_motion(m, s, detail::EomMode::ground);
    benchmark::DoNotOptimize(s.at_fps2);
  }
}
BENCHMARK(EquationsOfMotionOnTheGround)->Unit(benchmark::kNanosecond);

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
