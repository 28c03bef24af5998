#pragma once
// The inputs beyond the 1973 program on the wire: the runway and its
// environment in the conditions, the rule set and its choices in the rules,
// the aircraft's surface friction; and what the runs report of them. Each is
// read only when given and written back only when set, so a 1973 request
// reads and echoes as it always did.
#include <nlohmann/json.hpp>
#include <optional>

#include "json_reader.hpp"
#include "milstol/aircraft.hpp"
#include "milstol/conditions.hpp"
#include "milstol/results.hpp"

namespace milstol::api {

// "runway" and "wind", of the conditions or of a grid (every case's).
void read_runway_and_wind(ObjectReader& r, std::optional<Runway>& runway, std::optional<Wind>& wind);
void write_runway_and_wind(nlohmann::json& j, const std::optional<Runway>& runway, const std::optional<Wind>& wind);

// "runway", "wind", "field", "temperature" of the conditions.
void read_environment(ObjectReader& r, Conditions& c);
void write_environment(nlohmann::json& j, const Conditions& c);

// "standard", "wind_factors", "v1", "rotation_speed" (and the listed
// numbers) of the takeoff rules; "standard", "wind_factors", "flare" of the
// landing rules.
void read_rule_set(ObjectReader& r, TakeoffRules& t);
void read_rule_set(ObjectReader& r, LandingRules& l);
void write_rule_set(nlohmann::json& j, const TakeoffRules& t);
void write_rule_set(nlohmann::json& j, const LandingRules& l);

// The aircraft's "surface_friction".
void read_surface_friction(ObjectReader& r, AircraftDefinition& a);
void write_surface_friction(nlohmann::json& j, const AircraftDefinition& a);

// A run's runway report, and a distance against its available one.
nlohmann::json runway_report_json(const RunwayReport& r);
nlohmann::json distance_check_json(const DistanceCheck& d);

// What a takeoff or landing adds to its summary with these inputs:
// "runway", "engine_out_path", "all_engines_path", "far25".
void write_runway_results(nlohmann::json& j, const TakeoffResult& r);
void write_runway_results(nlohmann::json& j, const LandingResult& r);

}  // namespace milstol::api
