// One takeoff or one landing: POST /v1/takeoff, /v1/landing (and by aircraft id).
#include "milstol/api/service.hpp"

#include <memory>
#include <string>

#include "case_results.hpp"
#include "milstol/api/json_text.hpp"
#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"
#include "service_state.hpp"
#include "spliced_json.hpp"

namespace milstol::api {
namespace {

struct PhaseRequest {
  std::shared_ptr<const StoredAircraft> aircraft;
  Conditions conditions;
  HistoryOptions history;
  AccuracyOptions accuracy;
};

PhaseRequest read_common(ServiceState& state, ObjectReader& r, const std::string& path_id) {
  PhaseRequest p;
  p.aircraft = state.aircraft.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  p.conditions = parse_conditions(r.raw("conditions"), "/conditions");
  if (r.has("options")) p.history = parse_history_options(r.raw("options"), "/options");
  p.accuracy = read_accuracy(r);
  return p;
}

// The head's members in key order, as a json object of them wrote them,
// then the result.
Response phase_response(const RunContext& q, const std::string& conditions_json, const std::string& rules_json,
                        const std::string& result, bool hit) {
  std::string aircraft_id;
  append_json_string(aircraft_id, q.aircraft.id);
  Response r;
  r.body = SplicedObject::of_text("{}")
               .add("accuracy", q.accuracy_json())
               .add("aircraft_id", aircraft_id)
               .add("conditions", conditions_json)
               .add("rules", rules_json)
               .add("result", result)
               .finish();
  r.say_cached(hit);
  return r;
}

template <typename Rules>
Response solve_route(ServiceState& state, std::string_view body, const std::string& path_id,
                     Rules (*read_rules)(ObjectReader&)) {
  const json j = parse_request_body(body, state.body_limits());
  ObjectReader r(j, "");
  PhaseRequest p = read_common(state, r, path_id);
  const Rules rules = read_rules(r);
  r.finish();
  bool hit = false;
  const std::string conditions_json = dump_text(to_json(p.conditions));
  const std::string rules_json = dump_text(to_json(rules));
  const RunContext q{*p.aircraft, p.history, state.deadline(), p.accuracy};
  const auto result = case_result(state, q, p.conditions, conditions_json, rules, rules_json, &hit);
  return phase_response(q, conditions_json, rules_json, *result, hit);
}

}  // namespace

Response Service::takeoff(std::string_view body, const std::string& path_id) {
  return solve_route(*state_, body, path_id, read_takeoff_rules);
}

Response Service::landing(std::string_view body, const std::string& path_id) {
  return solve_route(*state_, body, path_id, read_landing_rules);
}

}  // namespace milstol::api
