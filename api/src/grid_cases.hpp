#pragma once
// Every case of a grid solved (or found in the result cache) and written as
// the JSON array of the matrix's "cases".
#include <chrono>
#include <string>

#include "grid_axes.hpp"
#include "service_state.hpp"

namespace milstol::api {

// The cases run weight fastest, then runway altitude (the 1973 executive's
// DO loops: altitude outer, weight inner), then headwind, then atmosphere.
// Each case's cached result is spliced in as it is; `hits` is increased by
// the number of results the cache had.
std::string solve_grid(ServiceState& state, const StoredAircraft& a, const Grid& g, const AccuracyOptions& accuracy,
                       std::chrono::steady_clock::time_point deadline, unsigned threads, size_t* hits);

}  // namespace milstol::api
