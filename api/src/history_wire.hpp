#pragma once
// A run's time history on the wire: the printed conditions and, with "all",
// the integration steps (thinned to one per interval when asked), as rows
// (one array of values per condition or step) or as columns (one array per
// variable, with the units), each value to the digits asked for.
#include <nlohmann/json.hpp>
#include <vector>

#include "milstol/api/wire.hpp"
#include "milstol/results.hpp"

namespace milstol::api {

// `segment_names`: {"1": "liftoff alpha", ...} for the phase.
nlohmann::json history_json(const std::vector<HistoryRow>& rows, const HistoryOptions& options,
                            const nlohmann::json& segment_names);

}  // namespace milstol::api
