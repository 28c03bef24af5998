// The deck path against the solver on the same cases: a takeoff deck of 1
// and of 100 cases (bench/decks/) through Service::deck, a fresh service each
// time so every case is solved, and the same 100 cases solved straight by
// the core. The marginal cost of a case through the service is
// (DeckThroughTheService/100 - DeckThroughTheService/1) / 99, read against
// DeckCasesSolvedAlone's time per case (bench/compare.sh prints the ratio).
#include <benchmark/benchmark.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "milstol/api/service.hpp"
#include "milstol/deck/deck_reader.hpp"
#include "milstol/solver.hpp"

namespace {

std::string deck_text(int cases) {
  const std::string path = std::string(MILSTOL_BENCH_DECKS_DIR) + "/takeoff-" + std::to_string(cases) +
                           (cases == 1 ? "-case.txt" : "-cases.txt");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Argument: the deck's cases (1 or 100).
void DeckThroughTheService(benchmark::State& state) {
  const std::string deck = deck_text(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    milstol::api::Service service;
    benchmark::DoNotOptimize(service.deck(deck).body.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(DeckThroughTheService)->Arg(1)->Arg(100)->Unit(benchmark::kMillisecond);

// The 100-case deck's takeoffs, each solved by the core with the deck's
// aircraft, rules and atmosphere: what the deck path costs without JSON.
void DeckCasesSolvedAlone(benchmark::State& state) {
  const milstol::deck::Deck d = milstol::deck::read_deck(deck_text(100));
  const milstol::deck::DeckRun& run = d.runs.at(0);
  const auto aircraft = milstol::Aircraft::build(run.aircraft);
  for (auto _ : state)
    for (double h : run.runway_altitudes_ft)
      for (double w : run.weights_lb) {
        const auto r = milstol::solve_takeoff(*aircraft, {w, h, run.headwind_kt, run.atmosphere}, run.takeoff_rules);
        benchmark::DoNotOptimize(r.status);
      }
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(DeckCasesSolvedAlone)->Unit(benchmark::kMillisecond);

}  // namespace
