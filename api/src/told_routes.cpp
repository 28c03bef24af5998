// The military TOLD card: POST /v1/told (and by aircraft id), as JSON or
// fixed-width text, and the heaviest weight whose card has a decision speed
// (POST /v1/told/weight-limit).
#include "milstol/api/service.hpp"

#include <cmath>
#include <string>

#include "analysis_fields.hpp"
#include "case_results.hpp"
#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/errors.hpp"
#include "service_state.hpp"
#include "spliced_json.hpp"
#include "told_text.hpp"
#include "told_wire.hpp"

namespace milstol::api {
namespace {

// The request field that the core's complaint about a card names: the
// rules' and the landing weight's own, the runway's under the conditions.
std::string told_pointer(const std::string& field) {
  for (const char* own : {"takeoff_rules", "landing_rules", "landing_weight_lb", "min_weight_lb", "max_weight_lb",
                          "weight_tolerance_lb", "min_climb_rate_fpm"})
    if (field.rfind(own, 0) == 0) return "/" + field;
  if (field == "distance_available_ft") return "/conditions/runway/distances/takeoff_run_available_ft";
  return "/conditions/" + field;
}

template <typename Solve>
auto refusing_bad_input(Solve&& solve) {
  try {
    return solve();
  } catch (const InvalidInput& e) {
    throw invalid_field(told_pointer(e.field()), e.rule());
  }
}

// The runway a card is for must declare its TORA, refused before any run.
void require_tora(const Conditions& c) {
  if (!c.runway || !c.runway->distances.takeoff_run_available_ft)
    throw invalid_field("/conditions/runway/distances/takeoff_run_available_ft",
                        "is required: a TOLD card is for a runway (give conditions.runway.distances)");
}

}  // namespace

Response Service::told(std::string_view body, const std::string& path_id, ToldFormat format) {
  const json j = parse_request_body(body, state_->body_limits());
  ObjectReader r(j, "");
  const auto aircraft = state_->aircraft.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  const Conditions conditions = parse_conditions(r.raw("conditions"), "/conditions");
  const ToldRules rules = read_told_rules(r);
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  require_tora(conditions);
  refusing_bad_input([&] {
    validate(rules);
    return 0;
  });

  json head{{"aircraft_id", aircraft->id}, {"accuracy", to_json(accuracy)}, {"conditions", to_json(conditions)}};
  write_told_rules(head, rules);
  json rules_echo = head;
  rules_echo.erase("aircraft_id");
  rules_echo.erase("accuracy");
  rules_echo.erase("conditions");
  const HistoryOptions no_history;
  const RunContext run{*aircraft, no_history, state_->deadline(), accuracy};
  bool hit = false;
  const auto card = state_->results.cached(
      "told", aircraft->id, dump_text(head["conditions"]), dump_text(rules_echo), run.options_key(), &hit, [&] {
        const ToldCard c = refusing_bad_input([&] {
          return solve_told(*aircraft->aircraft, conditions, rules, run.options());
        });
        const bool cut = c.status == ToldStatus::deadline_exceeded || run.expired();
        return std::pair(dump_text(to_json(c)), !cut);
      });
  Response resp;
  resp.say_cached(hit);
  if (format == ToldFormat::text) {
    resp.content_type = "text/plain; charset=utf-8";
    resp.body = told_card_text(head, json::parse(*card), aircraft->aircraft->definition().name);
    return resp;
  }
  resp.body = SplicedObject(head).add("card", *card).finish();
  return resp;
}

Response Service::told_weight_limit(std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, state_->body_limits());
  ObjectReader r(j, "");
  const auto aircraft = state_->aircraft.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  WeightLimitQuery q;
  q.conditions = parse_conditions_without_weight(r.raw("conditions"), "/conditions",
                                                 "is what this analysis finds; give min_weight_lb and max_weight_lb");
  const ToldRules rules = read_told_rules(r);
  if (rules.landing || rules.landing_weight_lb)
    throw invalid_field(r.pointer_of(rules.landing ? "landing_rules" : "landing_weight_lb"),
                        "is not used: the weight limit is the takeoff's (POST /v1/told for the landing)");
  q.min_weight_lb = r.required_number("min_weight_lb");
  q.max_weight_lb = r.required_number("max_weight_lb");
  const double climb = r.number("min_climb_rate_fpm", absent);
  if (!std::isnan(climb)) q.min_climb_rate_fpm = climb;
  q.weight_tolerance_lb = r.number("weight_tolerance_lb", q.weight_tolerance_lb);
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  require_tora(q.conditions);
  check_weight(q.min_weight_lb, q.conditions, "/min_weight_lb");
  check_weight(q.max_weight_lb, q.conditions, "/max_weight_lb");
  refusing_bad_input([&] {
    validate(rules);
    return 0;
  });

  json query{{"conditions", to_json_without_weight(q.conditions)},
             {"min_weight_lb", q.min_weight_lb},
             {"max_weight_lb", q.max_weight_lb},
             {"weight_tolerance_lb", q.weight_tolerance_lb}};
  if (q.min_climb_rate_fpm) query["min_climb_rate_fpm"] = *q.min_climb_rate_fpm;
  write_told_rules(query, rules);
  const HistoryOptions no_history;
  const RunContext run{*aircraft, no_history, state_->deadline(), accuracy};
  bool hit = false;
  const auto analysis =
      state_->results.cached("told-weight-limit", aircraft->id, dump_text(query), "", run.options_key(), &hit, [&] {
        const ToldWeightLimit w = refusing_bad_input([&] {
          return milstol::told_weight_limit(*aircraft->aircraft, q, rules, run.options());
        });
        SplicedObject text(json{{"weight_limit", to_json(w)}});
        if (w.result) text.add("card", dump_text(to_json(*w.result)));
        const bool cut = w.status == WeightLimitStatus::deadline_exceeded ||
                         (w.result && w.result->status == ToldStatus::deadline_exceeded) || run.expired();
        return std::pair(text.finish(), !cut);
      });
  json head = std::move(query);
  head["aircraft_id"] = aircraft->id;
  head["accuracy"] = to_json(accuracy);
  Response resp;
  resp.body = SplicedObject(head).add_members_of(*analysis).finish();
  resp.say_cached(hit);
  return resp;
}

}  // namespace milstol::api
