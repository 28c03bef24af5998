#pragma once
// What every route of the service shares: the configuration (held here
// once), the aircraft store, the result cache and the solver counters.
#include <chrono>

#include "aircraft_store.hpp"
#include "milstol/api/service.hpp"
#include "request_body.hpp"
#include "result_cache.hpp"
#include "solver_counters.hpp"

namespace milstol::api {

struct ServiceState {
  explicit ServiceState(const ServiceConfig& c)
      : config(c), aircraft(c.aircraft_cache_bytes), results(c.result_cache_bytes) {}

  const ServiceConfig config;
  AircraftStore aircraft;
  ResultCache results;
  SolverCounters counters;

  // The limits every JSON request body is parsed with.
  BodyLimits body_limits() const { return {config.max_json_depth, config.max_json_values}; }
  // The deadline of the request being served (every case of a grid shares it).
  std::chrono::steady_clock::time_point deadline() const {
    return std::chrono::steady_clock::now() + config.compute_deadline;
  }
  // The threads a grid's cases or a chart's curves share.
  unsigned threads() const;
};

}  // namespace milstol::api
