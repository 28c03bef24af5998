// The server's coders (server/src/compressor.hpp) on the service's own
// answers: a takeoff without history (1.7 KB) and with its full history
// (76 KB), each coded by one reused compressor, as a worker codes a fresh
// answer. bytes_per_second is of the plain answer; coded_bytes is the output.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "compressor.hpp"
#include "milstol/api/service.hpp"

namespace {

using milstol::server::ContentCoding;

std::string takeoff_answer(bool history) {
  char body[400];
  std::snprintf(body, sizeof body,
                R"({"aircraft_id":"%s","conditions":{"weight_lb":125000.125,"runway_altitude_ft":2500,)"
                R"("atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}%s})",
                milstol::api::Service::sample_aircraft_id, history ? R"(,"options":{"history":"all"})" : "");
  milstol::api::Service service;
  return service.takeoff(body).body;
}

// Arguments: the coding (1 gzip, 2 brotli), and history (0 or 1).
void CodeAnAnswer(benchmark::State& state) {
  const auto coding = state.range(0) == 1 ? ContentCoding::gzip : ContentCoding::brotli;
  const std::string answer = takeoff_answer(state.range(1) == 1);
  milstol::server::Compressor compressor;
  size_t coded = 0;
  for (auto _ : state) {
    coded = compressor.compress(answer, coding).size();
    benchmark::DoNotOptimize(coded);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * answer.size()));
  state.counters["plain_bytes"] = static_cast<double>(answer.size());
  state.counters["coded_bytes"] = static_cast<double>(coded);
}
BENCHMARK(CodeAnAnswer)->ArgsProduct({{1, 2}, {0, 1}})->ArgNames({"coding", "history"})->Unit(benchmark::kMicrosecond);

}  // namespace
