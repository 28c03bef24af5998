#pragma once
// A run's time history on the wire: the printed conditions and, with "all",
// the integration steps (thinned to one per interval when asked), as rows
// (one array of values per condition or step) or as columns (one array per
// variable, with the units), each value to the digits asked for.
#include <nlohmann/json.hpp>
#include <vector>

#include "milstol/api/json_text.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/results.hpp"

namespace milstol::api {

// The history object written as the next value of `out`, its members in
// key order. `segment_names`: {"1": "liftoff alpha", ...} for the phase.
void write_history(JsonText& out, const std::vector<HistoryRow>& rows, const HistoryOptions& options,
                   const nlohmann::json& segment_names);

}  // namespace milstol::api
