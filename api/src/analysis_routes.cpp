// The planner analyses but the charts (chart_routes.cpp): the heaviest
// weight the distance available takes (POST /v1/takeoff/weight-limit,
// /v1/landing/weight-limit) and how the field length moves with each
// condition (/v1/takeoff/sensitivities, /v1/landing/sensitivities). Takeoff
// and landing share each route's code through their phase's PhaseRoutes.
#include "milstol/api/service.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "analysis_fields.hpp"
#include "case_results.hpp"
#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/errors.hpp"
#include "milstol/planner.hpp"
#include "service_state.hpp"
#include "result_text.hpp"
#include "spliced_json.hpp"

namespace milstol::api {
namespace {

// What the routes need of a phase: takeoff and landing differ only in
// these, so each route is written once.
template <typename Rules, typename WeightLimit>
struct PhaseRoutes {
  Phase phase;
  const char* weight_limit_kind;  // the result cache's kinds
  const char* sensitivities_kind;
  // The request's distance available, and the runway's declared distance
  // that is the limit instead when the runway has one.
  const char* available_field;
  const char* declared_field;
  std::optional<double> DeclaredDistances::*declared;
  bool has_climb_rate;  // a weight limit may ask for min_climb_rate_fpm
  Rules (*read_rules)(ObjectReader&);
  WeightLimit (*weight_limit)(const Aircraft&, const WeightLimitQuery&, const Rules&, const SolveOptions&);
  SensitivityReport (*sensitivities)(const Aircraft&, const Conditions&, const Rules&, const SolveOptions&,
                                     const SensitivitySteps&);

  std::optional<double> declared_ft(const Conditions& c) const {
    return c.runway ? c.runway->distances.*declared : std::nullopt;
  }
};

constexpr PhaseRoutes<TakeoffRules, TakeoffWeightLimit> takeoff_routes{
    .phase = Phase::takeoff,
    .weight_limit_kind = "takeoff-weight-limit",
    .sensitivities_kind = "takeoff-sensitivities",
    .available_field = "runway_length_available_ft",
    .declared_field = "takeoff_run_available_ft",
    .declared = &DeclaredDistances::takeoff_run_available_ft,
    .has_climb_rate = true,
    .read_rules = read_takeoff_rules,
    .weight_limit = milstol::takeoff_weight_limit,
    .sensitivities = milstol::takeoff_sensitivities};

constexpr PhaseRoutes<LandingRules, LandingWeightLimit> landing_routes{
    .phase = Phase::landing,
    .weight_limit_kind = "landing-weight-limit",
    .sensitivities_kind = "landing-sensitivities",
    .available_field = "landing_distance_available_ft",
    .declared_field = "landing_distance_available_ft",
    .declared = &DeclaredDistances::landing_distance_available_ft,
    .has_climb_rate = false,
    .read_rules = read_landing_rules,
    .weight_limit = milstol::landing_weight_limit,
    .sensitivities = milstol::landing_sensitivities};

// The head of an analysis' answer with the cached analysis object's members
// after it.
Response analysis_response(const json& head, const std::string& analysis, bool hit) {
  Response r;
  r.body = SplicedObject(head).add_members_of(analysis).finish();
  r.say_cached(hit);
  return r;
}

template <typename Rules, typename WeightLimit>
Response weight_limit_route(const PhaseRoutes<Rules, WeightLimit>& p, ServiceState& state, std::string_view body,
                            const std::string& path_id) {
  const json j = parse_request_body(body, state.body_limits());
  ObjectReader r(j, "");
  const auto aircraft = state.aircraft.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  WeightLimitQuery q;
  q.conditions = parse_conditions_without_weight(r.raw("conditions"), "/conditions",
                                                 "is what this analysis finds; give min_weight_lb and max_weight_lb");
  const Rules rules = p.read_rules(r);
  // The runway's declared distance is the limit when it has one; the
  // distance available is given only without it.
  const std::optional<double> declared_ft = p.declared_ft(q.conditions);
  if (declared_ft && r.has(p.available_field))
    throw invalid_field(r.pointer_of(p.available_field),
                        std::string("must be absent with the runway's declared distances (conditions/runway/distances/") +
                            p.declared_field + " is the limit)");
  if (!declared_ft) {
    if (!r.has(p.available_field))
      throw invalid_field(r.pointer_of(p.available_field),
                          std::string("is required, unless the runway declares conditions/runway/distances/") +
                              p.declared_field);
    q.distance_available_ft = r.required_number(p.available_field);
  }
  q.min_weight_lb = r.required_number("min_weight_lb");
  q.max_weight_lb = r.required_number("max_weight_lb");
  if (p.has_climb_rate) {
    const double climb = r.number("min_climb_rate_fpm", absent);
    if (!std::isnan(climb)) q.min_climb_rate_fpm = climb;
  }
  q.weight_tolerance_lb = r.number("weight_tolerance_lb", q.weight_tolerance_lb);
  HistoryOptions history;
  if (r.has("options")) history = parse_history_options(r.raw("options"), "/options");
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  check_weight(q.min_weight_lb, q.conditions, "/min_weight_lb");
  check_weight(q.max_weight_lb, q.conditions, "/max_weight_lb");

  json query{{"conditions", to_json_without_weight(q.conditions)},
             {"min_weight_lb", q.min_weight_lb},
             {"max_weight_lb", q.max_weight_lb},
             {"weight_tolerance_lb", q.weight_tolerance_lb}};
  if (!declared_ft) query[p.available_field] = q.distance_available_ft;
  if (q.min_climb_rate_fpm) query["min_climb_rate_fpm"] = *q.min_climb_rate_fpm;
  const std::optional<double> compared_ft = compared_distance_ft(
      declared_ft ? std::nullopt : std::optional<double>(q.distance_available_ft), declared_ft, rules.standard);
  const json rules_json = to_json(rules);
  const RunContext req{*aircraft, history, state.deadline(), accuracy};
  bool hit = false;
  const auto analysis = state.results.cached(p.weight_limit_kind, aircraft->id, dump_text(query), dump_text(rules_json),
                                    req.options_key(), &hit, [&] {
    const auto w = [&] {
      try {
        return p.weight_limit(*aircraft->aircraft, q, rules, req.options());
      } catch (const InvalidInput& e) {
        throw invalid_field(query_pointer(e.field(), "/" + std::string(p.available_field), "/conditions"), e.rule());
      }
    }();
    state.counters.count_runs(p.phase, w.solver_runs);
    SplicedObject text(json{{"weight_limit", to_json(w, compared_ft)}});
    if (w.result) text.add("result", result_text(*w.result, history));
    const bool cut = w.status == WeightLimitStatus::deadline_exceeded || (w.result && cut_short(*w.result)) ||
                     req.expired();
    return std::pair(text.finish(), !cut);
  });
  json head = std::move(query);
  head["aircraft_id"] = aircraft->id;
  head["accuracy"] = to_json(accuracy);
  head["rules"] = rules_json;
  return analysis_response(head, *analysis, hit);
}

// The request field that the core's complaint about a sensitivity request
// names (its steps are "steps/altitude_ft" and so on).
std::string sensitivities_pointer(const std::string& field) {
  if (field == "steps/altitude_ft") return "/steps/runway_altitude_ft";
  if (field == "steps/slope_percent") return "/steps/runway_slope_percent";
  if (field == "steps/wind_kt") return "/steps/wind_speed_kt";
  if (field.rfind("steps/", 0) == 0) return "/" + field;
  return query_pointer(field, "", "/conditions");
}

template <typename Rules, typename WeightLimit>
Response sensitivities_route(const PhaseRoutes<Rules, WeightLimit>& p, ServiceState& state, std::string_view body,
                             const std::string& path_id) {
  const json j = parse_request_body(body, state.body_limits());
  ObjectReader r(j, "");
  const auto aircraft = state.aircraft.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  const Conditions conditions = parse_conditions(r.raw("conditions"), "/conditions");
  const Rules rules = p.read_rules(r);
  const SensitivitySteps steps =
      r.has("steps") ? parse_sensitivity_steps(r.raw("steps"), "/steps") : SensitivitySteps{};
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();

  json inputs{{"conditions", to_json(conditions)}, {"steps", to_json(steps)}};
  const json rules_json = to_json(rules);
  const HistoryOptions no_history;
  const RunContext req{*aircraft, no_history, state.deadline(), accuracy};
  bool hit = false;
  const auto analysis = state.results.cached(p.sensitivities_kind, aircraft->id, dump_text(inputs), dump_text(rules_json),
                                    req.options_key(), &hit, [&] {
    const SensitivityReport report = [&] {
      try {
        return p.sensitivities(*aircraft->aircraft, conditions, rules, req.options(), steps);
      } catch (const InvalidInput& e) {
        throw invalid_field(sensitivities_pointer(e.field()), e.rule());
      }
    }();
    state.counters.count_runs(p.phase, report.solver_runs);
    const bool cut = report.base_status == "deadline_exceeded" || req.expired();
    return std::pair(dump_text(to_json(report, p.phase)), !cut);
  });
  json head = std::move(inputs);
  head["aircraft_id"] = aircraft->id;
  head["accuracy"] = to_json(accuracy);
  head["rules"] = rules_json;
  return analysis_response(head, *analysis, hit);
}

}  // namespace

Response Service::takeoff_weight_limit(std::string_view body, const std::string& path_id) {
  return weight_limit_route(takeoff_routes, *state_, body, path_id);
}

Response Service::landing_weight_limit(std::string_view body, const std::string& path_id) {
  return weight_limit_route(landing_routes, *state_, body, path_id);
}

Response Service::takeoff_sensitivities(std::string_view body, const std::string& path_id) {
  return sensitivities_route(takeoff_routes, *state_, body, path_id);
}

Response Service::landing_sensitivities(std::string_view body, const std::string& path_id) {
  return sensitivities_route(landing_routes, *state_, body, path_id);
}

}  // namespace milstol::api
