#pragma once
// One case's result JSON, from the result cache or solved now (what the
// single runs, the matrix and the decks answer with), and the fields every
// run of a request reads: "accuracy", and one phase's "rules".
#include <chrono>
#include <memory>
#include <string>

// service.hpp (through service_state.hpp) before wire.hpp: the other way
// round, ChartFormat::json would shadow api::json.
#include "service_state.hpp"

#include "json_reader.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/solver.hpp"

namespace milstol::api {

// "accuracy", when the request has it (else faithful).
AccuracyOptions read_accuracy(ObjectReader& r);

// What every run of one request shares.
struct RunContext {
  RunContext(const StoredAircraft& a, const HistoryOptions& h, std::chrono::steady_clock::time_point d,
             AccuracyOptions acc);

  const StoredAircraft& aircraft;
  const HistoryOptions& history;
  std::chrono::steady_clock::time_point deadline;
  AccuracyOptions accuracy;

  SolveOptions options() const;
  // The options a result depends on, for its cache key (written once for
  // all the runs of a request).
  const std::string& options_key() const { return options_key_; }
  // dump_text(to_json(accuracy)), for an answer that echoes it.
  const std::string& accuracy_json() const { return accuracy_json_; }
  // Past the deadline some run may have been cut short: nothing computed
  // for this request is cached then.
  bool expired() const { return std::chrono::steady_clock::now() >= deadline; }

 private:
  std::string accuracy_json_, options_key_;
};

// Whether the run was stopped by the compute deadline (then its answer is
// not cached).
bool cut_short(const TakeoffResult& r);
bool cut_short(const LandingResult& r);

// "rules" of a one-phase request: a takeoff's are required (at least
// "vmcg_kt"), a landing's default to the 1973 program's.
TakeoffRules read_takeoff_rules(ObjectReader& r);
LandingRules read_landing_rules(ObjectReader& r);

// The takeoff or landing result JSON of one case. `conditions_json` is
// dump_text(to_json(c)) and `rules_json` dump_text(to_json(rules)), written
// once by the caller, which writes them into its answer too; `hit` says
// whether the result was cached.
std::shared_ptr<const std::string> case_result(ServiceState& state, const RunContext& q, const Conditions& c,
                                               const std::string& conditions_json, const TakeoffRules& rules,
                                               const std::string& rules_json, bool* hit);
std::shared_ptr<const std::string> case_result(ServiceState& state, const RunContext& q, const Conditions& c,
                                               const std::string& conditions_json, const LandingRules& rules,
                                               const std::string& rules_json, bool* hit);

}  // namespace milstol::api
