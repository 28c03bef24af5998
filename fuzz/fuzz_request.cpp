// Fuzzes the whole request path: JSON parsing, validation, the solver, and
// serialization, for the takeoff, landing, matrix, aircraft and analysis
// endpoints. The first byte picks the endpoint. Only Problem may escape: anything else is a bug.
#include <cstdint>
#include <string_view>

#include "milstol/api/service.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static milstol::api::Service service([] {
    milstol::api::ServiceConfig c;
    c.max_grid_cases = 70;  // a fuzzed grid stays quick: one curve with both weight limits
    c.compute_deadline = std::chrono::milliseconds(500);
    c.result_cache_bytes = 1 << 20;
    c.aircraft_cache_bytes = 1 << 20;
    c.matrix_threads = 1;
    return c;
  }());
  if (size == 0) return 0;
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    using milstol::api::ChartFormat;
    switch (data[0] % 10) {
      case 0: service.takeoff(body); break;
      case 1: service.landing(body); break;
      case 2: service.matrix(body); break;
      case 3: service.post_aircraft(body); break;
      case 4: service.takeoff_weight_limit(body); break;
      case 5: service.landing_weight_limit(body); break;
      case 6: service.takeoff_sensitivities(body); break;
      case 7: service.landing_sensitivities(body); break;
      case 8: service.charts(body); break;
      default: service.charts(body, {}, ChartFormat::csv_weight_limits); break;
    }
  } catch (const milstol::api::Problem&) {
  }
  return 0;
}
