#pragma once
// The TOLD card on the wire: its rules in a request, the card and its weight
// limit in the answer, and the aircraft's brakes and tires.
#include <nlohmann/json.hpp>

#include "json_reader.hpp"
#include "milstol/aircraft.hpp"
#include "milstol/planner.hpp"
#include "milstol/told.hpp"

namespace milstol::api {

// "takeoff_rules" (required), "landing_rules", "landing_weight_lb",
// "go_to_screen" of a TOLD request.
ToldRules read_told_rules(ObjectReader& r);
// The same, every field present (defaults filled in), as the answer echoes
// them; "landing_rules" and "landing_weight_lb" only when given.
void write_told_rules(nlohmann::json& j, const ToldRules& rules);

nlohmann::json to_json(const ToldCard& card);
nlohmann::json to_json(const ToldWeightLimit& w);

// The aircraft's "brakes_and_tires".
void read_brakes_and_tires(ObjectReader& r, AircraftDefinition& a);
void write_brakes_and_tires(nlohmann::json& j, const AircraftDefinition& a);

}  // namespace milstol::api
