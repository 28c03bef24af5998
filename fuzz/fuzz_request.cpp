// Fuzzes the whole request path: JSON parsing, validation, the solver, and
// serialization, for the takeoff, landing and matrix endpoints. The first
// byte picks the endpoint. Only Problem may escape: anything else is a bug.
#include <cstdint>
#include <string_view>

#include "milstol/api/service.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static milstol::api::Service service([] {
    milstol::api::ServiceConfig c;
    c.max_grid_cases = 20;  // a fuzzed grid must stay quick
    c.compute_deadline = std::chrono::milliseconds(500);
    c.result_cache_bytes = 1 << 20;
    c.aircraft_cache_bytes = 1 << 20;
    c.matrix_threads = 1;
    return c;
  }());
  if (size == 0) return 0;
  const std::string_view body(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: service.takeoff(body); break;
      case 1: service.landing(body); break;
      case 2: service.matrix(body); break;
      default: service.post_aircraft(body); break;
    }
  } catch (const milstol::api::Problem&) {
  }
  return 0;
}
