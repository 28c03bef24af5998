#pragma once
// Every case of a grid solved (or found in the result cache), and written as
// the JSON array of the matrix's "cases".
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "grid_axes.hpp"
#include "service_state.hpp"

namespace milstol::api {

// One case of a grid: its conditions and the result JSON of each phase the
// grid asks for (null for a phase it does not).
struct GridCase {
  Conditions conditions;
  std::string conditions_json;  // dump_text(to_json(conditions)), as conditions_text() writes it
  std::shared_ptr<const std::string> takeoff, landing;
};

// The cases run weight fastest, then runway altitude (the 1973 executive's
// DO loops: altitude outer, weight inner), then headwind, then atmosphere.
// `hits` is increased by the number of results the cache had.
std::vector<GridCase> solve_grid_cases(ServiceState& state, const StoredAircraft& a, const Grid& g,
                                       const AccuracyOptions& accuracy,
                                       std::chrono::steady_clock::time_point deadline, unsigned threads,
                                       size_t* hits);

// The matrix's "cases": each case's conditions, then "takeoff" and "landing"
// with each result spliced in as it is.
std::string solve_grid(ServiceState& state, const StoredAircraft& a, const Grid& g, const AccuracyOptions& accuracy,
                       std::chrono::steady_clock::time_point deadline, unsigned threads, size_t* hits);

}  // namespace milstol::api
