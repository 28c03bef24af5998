#include "case_results.hpp"

#include <utility>

#include "milstol/api/text.hpp"
#include "result_text.hpp"

namespace milstol::api {

AccuracyOptions read_accuracy(ObjectReader& r) {
  return r.has("accuracy") ? parse_accuracy(r.raw("accuracy"), "/accuracy") : AccuracyOptions{};
}

SolveOptions RunContext::options() const {
  SolveOptions o;
  o.record_history = history.detail != HistoryDetail::none;
  o.deadline = deadline;
  o.accuracy = accuracy;
  return o;
}

RunContext::RunContext(const StoredAircraft& a, const HistoryOptions& h, std::chrono::steady_clock::time_point d,
                       AccuracyOptions acc)
    : aircraft(a),
      history(h),
      deadline(d),
      accuracy(acc),
      accuracy_json_(dump_text(to_json(acc))),
      options_key_(dump_text(to_json(h)) + "\n" + accuracy_json_) {}

bool cut_short(const TakeoffResult& r) { return r.status == TakeoffStatus::deadline_exceeded; }
bool cut_short(const LandingResult& r) { return r.status == LandingStatus::deadline_exceeded; }

namespace {

TakeoffResult solve(const Aircraft& a, const Conditions& c, const TakeoffRules& rules, const SolveOptions& o) {
  return solve_takeoff(a, c, rules, o);
}
LandingResult solve(const Aircraft& a, const Conditions& c, const LandingRules& rules, const SolveOptions& o) {
  return solve_landing(a, c, rules, o);
}

template <typename Rules>
std::shared_ptr<const std::string> cached_case(ServiceState& state, const char* phase, const RunContext& q,
                                               const Conditions& c, const std::string& conditions_json,
                                               const Rules& rules, const std::string& rules_json, bool* hit) {
  return state.results.cached(phase, q.aircraft.id, conditions_json, rules_json, q.options_key(), hit, [&] {
    const auto r = solve(*q.aircraft.aircraft, c, rules, q.options());
    state.counters.count(r);
    return std::pair(result_text(r, q.history), !cut_short(r));
  });
}

}  // namespace

TakeoffRules read_takeoff_rules(ObjectReader& r) {
  if (!r.has("rules")) throw invalid_field("/rules", "is required (at least \"vmcg_kt\")");
  return parse_takeoff_rules(r.raw("rules"), "/rules");
}

LandingRules read_landing_rules(ObjectReader& r) {
  return r.has("rules") ? parse_landing_rules(r.raw("rules"), "/rules") : LandingRules{};
}

std::shared_ptr<const std::string> case_result(ServiceState& state, const RunContext& q, const Conditions& c,
                                               const std::string& conditions_json, const TakeoffRules& rules,
                                               const std::string& rules_json, bool* hit) {
  return cached_case(state, "takeoff", q, c, conditions_json, rules, rules_json, hit);
}

std::shared_ptr<const std::string> case_result(ServiceState& state, const RunContext& q, const Conditions& c,
                                               const std::string& conditions_json, const LandingRules& rules,
                                               const std::string& rules_json, bool* hit) {
  return cached_case(state, "landing", q, c, conditions_json, rules, rules_json, hit);
}

}  // namespace milstol::api
