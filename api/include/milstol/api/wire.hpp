#pragma once
// The JSON wire format: aircraft definitions, conditions and ground rules in,
// results out. Field names carry their units; every default is the 1973
// program's. Unknown fields are refused, so a misspelling never silently
// becomes a default.
#include <nlohmann/json.hpp>
#include <string>

#include "milstol/aircraft.hpp"
#include "milstol/conditions.hpp"
#include "milstol/results.hpp"

namespace milstol::api {

using nlohmann::json;

// Each parse_* throws Problem (422; 413 for a table longer than the service
// takes) naming the field by its JSON pointer under `pointer`.
AircraftDefinition parse_aircraft(const json& j, const std::string& pointer);
Conditions parse_conditions(const json& j, const std::string& pointer);
AtmosphereSpec parse_atmosphere(const json& j, const std::string& pointer);
TakeoffRules parse_takeoff_rules(const json& j, const std::string& pointer);
LandingRules parse_landing_rules(const json& j, const std::string& pointer);

// The typed structures back to JSON, every field written (defaults included):
// the canonical form that content hashes are taken over.
json to_json(const AircraftDefinition& a);
json to_json(const Conditions& c);
json to_json(const AtmosphereSpec& a);
json to_json(const TakeoffRules& r);
json to_json(const LandingRules& r);

enum class HistoryDetail { none, conditions, all };
struct HistoryOptions {
  HistoryDetail detail = HistoryDetail::none;
  double interval_s = 0.0;  // with `all`: keep a step only this far from the last kept one
};
HistoryOptions parse_history_options(const json& j, const std::string& pointer);
json to_json(const HistoryOptions& h);

json to_json(const TakeoffResult& r, const HistoryOptions& history);
json to_json(const LandingResult& r, const HistoryOptions& history);
json to_json(const Warning& w);

const char* to_string(Configuration c);
const char* to_string(DayType d);

}  // namespace milstol::api
