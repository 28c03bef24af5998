#pragma once
// The JSON wire format: aircraft definitions, conditions and ground rules in,
// results out. Field names carry their units; every default is the 1973
// program's. Unknown fields are refused, so a misspelling never silently
// becomes a default.
#include <nlohmann/json.hpp>
#include <string>

#include "milstol/aircraft.hpp"
#include "milstol/planner.hpp"
#include "milstol/conditions.hpp"
#include "milstol/results.hpp"
#include "milstol/solver.hpp"

namespace milstol::api {

using nlohmann::json;

// Each parse_* throws Problem (422; 413 for a table longer than the service
// takes) naming the field by its JSON pointer under `pointer`.
AircraftDefinition parse_aircraft(const json& j, const std::string& pointer);
Conditions parse_conditions(const json& j, const std::string& pointer);
// The conditions of an analysis that finds the weight: a "weight_lb" is
// refused with `weight_rule`; the weight of the result is 0.
Conditions parse_conditions_without_weight(const json& j, const std::string& pointer, const std::string& weight_rule);
AtmosphereSpec parse_atmosphere(const json& j, const std::string& pointer);
TakeoffRules parse_takeoff_rules(const json& j, const std::string& pointer);
LandingRules parse_landing_rules(const json& j, const std::string& pointer);

// The typed structures back to JSON, every field written (defaults included):
// the canonical form that content hashes are taken over.
json to_json(const AircraftDefinition& a);
json to_json(const Conditions& c);
json to_json_without_weight(const Conditions& c);
json to_json(const AtmosphereSpec& a);
json to_json(const TakeoffRules& r);
json to_json(const LandingRules& r);

enum class HistoryDetail { none, conditions, all };
// rows: one array of values per condition or step; columns: one array per
// variable, with the units (smaller, and what a chart takes).
enum class HistoryFormat { rows, columns };
struct HistoryOptions {
  HistoryDetail detail = HistoryDetail::none;
  double interval_s = 0.0;  // with `all`: keep a step only this far from the last kept one
  HistoryFormat format = HistoryFormat::rows;
  int digits = 17;  // significant digits of each value (17: every bit of the double)
};
HistoryOptions parse_history_options(const json& j, const std::string& pointer);
json to_json(const HistoryOptions& h);

// "accuracy": {"mode": "faithful"} (the default, the 1973 program) or
// {"mode": "converged", "tolerance": 1e-8}; the tolerance only with converged.
AccuracyOptions parse_accuracy(const json& j, const std::string& pointer);
json to_json(const AccuracyOptions& a);

// The steps of the sensitivities' differences, each > 0 (defaults: the core's).
SensitivitySteps parse_sensitivity_steps(const json& j, const std::string& pointer);
json to_json(const SensitivitySteps& s);

json to_json(const TakeoffResult& r, const HistoryOptions& history);
json to_json(const LandingResult& r, const HistoryOptions& history);
json to_json(const Warning& w);

// The analyses' answers. A weight limit is written without the run at the
// weight found (the caller adds it as "result"), with the distance available
// it was searched against; its field names say the phase
// (runway_length_available_ft, balanced_field_length_ft for a takeoff;
// landing_distance_available_ft, total_distance_ft for a landing).
json to_json(const TakeoffWeightLimit& w, double runway_length_available_ft);
json to_json(const LandingWeightLimit& w, double landing_distance_available_ft);
enum class Phase { takeoff, landing };
// {"base", "sensitivities", "solver_runs"}; a value that is not valid is null.
json to_json(const SensitivityReport& s, Phase phase);
// One curve: its altitude, atmosphere, a summary per weight and the weight
// limits that `request` asked for.
json to_json(const ChartCurve& c, const ChartRequest& request);

// The charts as RFC 4180 CSV (CRLF, a header row), from the "curves" array
// of the JSON answer: one row per curve point, or one per curve with its
// weight limits. Numbers are written as the JSON writes them; a phase not
// asked, or a null, is an empty cell.
std::string chart_points_csv(const json& curves);
std::string chart_weight_limits_csv(const json& curves);

const char* to_string(Configuration c);
const char* to_string(DayType d);

}  // namespace milstol::api
