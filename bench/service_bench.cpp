// A 100-point weight x altitude matrix through the service (JSON in and out,
// both phases), on one thread and on every core; the result cache is fresh
// each time so every case is solved.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "milstol/api/service.hpp"

namespace {

// `cases` weights x altitudes (10 altitudes, cases / 10 weights).
std::string matrix_request(int cases) {
  nlohmann::json weights = nlohmann::json::array(), altitudes = nlohmann::json::array();
  const int n_weights = std::max(1, cases / 10);
  for (int i = 0; i < n_weights; ++i) weights.push_back(110000 + 40000.0 * i / n_weights);
  for (int i = 0; i < std::min(cases, 10); ++i) altitudes.push_back(800 * i);
  return nlohmann::json{{"aircraft_id", milstol::api::Service::sample_aircraft_id},
                        {"weights_lb", weights},
                        {"runway_altitudes_ft", altitudes},
                        {"atmospheres", {{{"day", "hot"}}}},
                        {"takeoff_rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}},
                        {"landing_rules", {{"flap_deg", 50}, {"max_sink_rate_fps", 12}}}}
      .dump();
}

// Arguments: threads, cases (takeoff and landing each).
void Matrix(benchmark::State& state) {
  const std::string body = matrix_request(static_cast<int>(state.range(1)));
  milstol::api::ServiceConfig config;
  config.matrix_threads = static_cast<unsigned>(state.range(0));
  config.max_grid_cases = 100000;
  for (auto _ : state) {
    milstol::api::Service service(config);
    benchmark::DoNotOptimize(service.matrix(body).body.size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(1));
}
BENCHMARK(Matrix)->ArgsProduct({{1, 2}, {10, 100, 1000}})->ArgNames({"threads", "cases"})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void CachedTakeoffThroughTheService(benchmark::State& state) {
  milstol::api::Service service;
  const std::string body =
      R"({"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000,"runway_altitude_ft":2500,)"
      R"("atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}})";
  service.takeoff(body);
  for (auto _ : state) benchmark::DoNotOptimize(service.takeoff(body).body.size());
}
BENCHMARK(CachedTakeoffThroughTheService)->Unit(benchmark::kMicrosecond);

// An uncached takeoff (a new weight each time) through the service, with
// its full history (argument 1) or without (0): solve, write, cache.
void UncachedTakeoffThroughTheService(benchmark::State& state) {
  milstol::api::Service service;
  const char* options = state.range(0) ? R"(,"options":{"history":"all"})" : "";
  double weight_lb = 120000;
  for (auto _ : state) {
    weight_lb += 0.125;
    const std::string body = R"({"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":)" +
                             std::to_string(weight_lb) +
                             R"(,"runway_altitude_ft":2500,"atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85})" +
                             options + "}";
    benchmark::DoNotOptimize(service.takeoff(body).body.size());
  }
}
BENCHMARK(UncachedTakeoffThroughTheService)->Arg(0)->Arg(1)->ArgName("history")->Unit(benchmark::kMicrosecond);

}  // namespace
