#pragma once
// What the service's routes share (service.cpp: the aircraft, single runs,
// the matrix and decks; analysis_routes.cpp: the planner analyses): the aircraft
// store, the result cache, the request's deadline and the solver counters.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "json_reader.hpp"
#include "milstol/api/hashing.hpp"
#include "milstol/api/service.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/api/text.hpp"
#include "milstol/errors.hpp"
#include "milstol/solver.hpp"

namespace milstol::api {

Response json_response(int status, const json& body);

// `pointer` is the request field that named the id, empty when the path did.
Problem unknown_aircraft(const std::string& id, const std::string& pointer = "/aircraft_id");

// What a result depends on: the phase (or analysis), the aircraft, the
// canonical inputs, rules and options.
std::string result_key(const char* phase, const std::string& aircraft, const std::string& inputs,
                       const std::string& rules, const std::string& options);

// The allocations around one cache entry besides its text: a hash node, a
// list node, a shared_ptr control block, with malloc's headers (an estimate;
// docs/performance.md compares the accounted bytes with the RSS).
constexpr size_t entry_overhead_bytes = 192;

// What a stored aircraft is charged in its store: its canonical JSON and the
// tables built from it (about twice the JSON), plus the entry itself.
inline size_t footprint_bytes(const StoredAircraft& a) { return a.canonical.size() * 3 + 1024; }

// Runs `work(i)` for i in [0, n) on up to `threads` threads.
void parallel_for(size_t n, unsigned threads, const std::function<void(size_t)>& work);

// Checks every value of a grid axis with the core's rules, naming the
// element that breaks one.
void validate_axis(const std::vector<double>& values, const std::string& pointer,
                   const std::function<Conditions(double)>& make);

// The axes and rules of a grid: the matrix's, and the charts' (which have
// one "headwind_kt" instead of a "headwinds_kt" axis).
struct Grid {
  std::vector<double> weights_lb, altitudes_ft, headwinds_kt;
  std::vector<AtmosphereSpec> atmospheres;
  std::optional<TakeoffRules> takeoff;
  std::optional<LandingRules> landing;
  size_t size() const { return weights_lb.size() * altitudes_ft.size() * headwinds_kt.size() * atmospheres.size(); }
};
enum class HeadwindInput { axis, single };
// Reads the axes and the rules, refusing empty axes and a grid without rules.
Grid read_grid_axes(ObjectReader& r, HeadwindInput headwind);
// 422 grid-too-large when `cases` is over `max_cases`; `how` says how they were counted.
void check_grid_size(size_t cases, size_t max_cases, const std::string& how);
// Checks every axis value with the core's rules.
void validate_grid_axes(const Grid& g, HeadwindInput headwind);

// "accuracy", when the request has it (else faithful).
AccuracyOptions read_accuracy(ObjectReader& r);

struct Service::Impl {
  explicit Impl(const ServiceConfig& c) : config(c), aircraft(c.aircraft_cache_bytes), results(c.result_cache_bytes) {}

  ServiceConfig config;
  LruCache<StoredAircraft> aircraft;
  std::unordered_map<std::string, std::shared_ptr<const StoredAircraft>> builtins;  // by readable id and by hash
  std::vector<std::string> builtin_ids;                                             // the readable ones, listed
  LruCache<std::string> results;
  std::atomic<unsigned long long> solves_takeoff{0}, solves_landing{0}, balance_iterations{0}, stall_iterations{0},
      not_converged{0};

  // The deadline of the request being served (every case of a grid shares it).
  std::chrono::steady_clock::time_point deadline() const {
    return std::chrono::steady_clock::now() + config.compute_deadline;
  }

  unsigned threads() const { return config.matrix_threads ? config.matrix_threads : std::thread::hardware_concurrency(); }

  // Validates, builds and stores a definition; `created` says whether it was new.
  std::shared_ptr<const StoredAircraft> store(AircraftDefinition definition, const std::string& pointer,
                                              bool* created = nullptr) {
    const std::string id = aircraft_id(definition);
    if (auto b = find_builtin(id)) {
      if (created) *created = false;
      return b;
    }
    if (auto found = aircraft.find(id)) {
      if (created) *created = false;
      return found;
    }
    auto stored = std::make_shared<StoredAircraft>();
    stored->id = id;
    stored->canonical = canonical_json(definition);
    try {
      stored->aircraft = Aircraft::build(std::move(definition));
    } catch (const InvalidInput& e) {
      throw invalid_field(pointer + "/" + e.field(), e.rule());
    }
    const size_t bytes = footprint_bytes(*stored);
    const bool inserted = aircraft.insert(id, stored, bytes);
    if (created) *created = inserted;
    return stored;
  }

  std::shared_ptr<const StoredAircraft> find_builtin(const std::string& id) const {
    const auto it = builtins.find(id);
    return it == builtins.end() ? nullptr : it->second;
  }

  std::shared_ptr<const StoredAircraft> find(const std::string& id) {
    if (auto b = find_builtin(id)) return b;
    return aircraft.find(id);
  }

  // "aircraft" inline, "aircraft_id", or the id in the path: exactly one source.
  std::shared_ptr<const StoredAircraft> resolve(ObjectReader& r, const std::string& path_id) {
    const bool inline_definition = r.has("aircraft");
    const bool by_id = r.has("aircraft_id");
    if (!path_id.empty()) {
      if (inline_definition)
        throw invalid_field(r.pointer_of("aircraft"), "must not be given when the path names the aircraft");
      if (by_id && r.string("aircraft_id", "", 100) != path_id)
        throw invalid_field(r.pointer_of("aircraft_id"), "differs from the aircraft id in the path");
      auto found = find(path_id);
      if (!found) throw unknown_aircraft(path_id, "");
      return found;
    }
    if (inline_definition && by_id)
      throw invalid_field("/aircraft_id", "give either \"aircraft\" or \"aircraft_id\", not both");
    if (inline_definition) return store(parse_aircraft(r.raw("aircraft"), r.pointer_of("aircraft")), "/aircraft");
    if (!by_id) throw invalid_field("/aircraft", "is required (or \"aircraft_id\")");
    const std::string id = r.string("aircraft_id", "", 100);
    auto found = find(id);
    if (!found) throw unknown_aircraft(id);
    return found;
  }

  void count(const TakeoffResult& t) {
    ++solves_takeoff;
    balance_iterations += static_cast<unsigned long long>(t.balance_iterations);
    stall_iterations += static_cast<unsigned long long>(t.stall_iterations);
    if (t.status != TakeoffStatus::balanced && t.status != TakeoffStatus::balanced_at_vmcg) ++not_converged;
  }
  void count(const LandingResult& l) {
    ++solves_landing;
    stall_iterations += static_cast<unsigned long long>(l.stall_iterations);
    if (l.status != LandingStatus::ok) ++not_converged;
  }
  // The runs of an analysis, whose results the core keeps to itself.
  void count_runs(Phase phase, int runs) {
    (phase == Phase::takeoff ? solves_takeoff : solves_landing) += static_cast<unsigned long long>(runs);
  }

  // The result JSON for one case (or analysis), from the cache or solved now
  // by `solve`, which returns the JSON and whether it may be cached (a run
  // cut short by the deadline says nothing about its inputs and is not kept).
  template <typename Solve>
  std::shared_ptr<const std::string> cached(const char* phase, const StoredAircraft& a, const std::string& inputs,
                                            const std::string& rules_json, const std::string& options, bool* hit,
                                            Solve&& solve) {
    const std::string key = result_key(phase, a.id, inputs, rules_json, options);
    if (auto found = results.find(key)) {
      *hit = true;
      return found;
    }
    *hit = false;
    auto [text, cacheable] = solve();
    text.shrink_to_fit();  // dump() leaves up to twice the capacity it needs
    auto body = std::make_shared<const std::string>(std::move(text));
    // What the entry holds: the text, the key in the index and in the list,
    // and the nodes and control block around them.
    if (cacheable) results.insert(key, body, body->capacity() + 2 * key.capacity() + entry_overhead_bytes);
    return body;
  }

  struct Request {
    const StoredAircraft& aircraft;
    const HistoryOptions& history;
    std::chrono::steady_clock::time_point deadline;
    AccuracyOptions accuracy;
    SolveOptions options() const {
      SolveOptions o;
      o.record_history = history.detail != HistoryDetail::none;
      o.deadline = deadline;
      o.accuracy = accuracy;
      return o;
    }
    // The options a result depends on, for its cache key.
    std::string options_key() const { return dump_text(to_json(history)) + "\n" + dump_text(to_json(accuracy)); }
    // Past the deadline some run may have been cut short: nothing computed
    // for this request is cached then.
    bool expired() const { return std::chrono::steady_clock::now() >= deadline; }
  };

  std::shared_ptr<const std::string> takeoff_result(const Request& q, const Conditions& c, const TakeoffRules& rules,
                                                    const std::string& rules_json, bool* hit) {
    return cached("takeoff", q.aircraft, dump_text(to_json(c)), rules_json, q.options_key(), hit, [&] {
      const TakeoffResult r = solve_takeoff(*q.aircraft.aircraft, c, rules, q.options());
      count(r);
      return std::pair(dump_text(to_json(r, q.history)), r.status != TakeoffStatus::deadline_exceeded);
    });
  }

  std::shared_ptr<const std::string> landing_result(const Request& q, const Conditions& c, const LandingRules& rules,
                                                    const std::string& rules_json, bool* hit) {
    return cached("landing", q.aircraft, dump_text(to_json(c)), rules_json, q.options_key(), hit, [&] {
      const LandingResult r = solve_landing(*q.aircraft.aircraft, c, rules, q.options());
      count(r);
      return std::pair(dump_text(to_json(r, q.history)), r.status != LandingStatus::deadline_exceeded);
    });
  }
};

}  // namespace milstol::api
