// Fuzzes the aircraft definition parser and validator, and builds the tables
// of whatever passes.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "milstol/api/hashing.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/api/wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const milstol::AircraftDefinition d = milstol::api::parse_aircraft(j, "");
    const auto aircraft = milstol::Aircraft::build(d);
    (void)milstol::api::aircraft_id(aircraft->definition());
  } catch (const milstol::api::Problem&) {
  }
  return 0;
}
