#include "milstol/api/service.hpp"

#include <algorithm>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "json_reader.hpp"
#include "milstol/api/hashing.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/api/text.hpp"
#include "milstol/deck/deck_reader.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "request_body.hpp"
#include "service_impl.hpp"

namespace milstol::api {

Response json_response(int status, const json& body) {
  Response r;
  r.status = status;
  r.body = dump_text(body);
  return r;
}

std::string result_key(const char* phase, const std::string& aircraft, const std::string& inputs,
                       const std::string& rules, const std::string& options) {
  return sha256_hex(std::string(phase) + "\n" + aircraft + "\n" + inputs + "\n" + rules + "\n" + options);
}

Problem unknown_aircraft(const std::string& id, const std::string& pointer) {
  return Problem(404, "unknown-aircraft", "Unknown aircraft id",
                 (pointer.empty() ? "" : pointer + ": ") + "aircraft " + id +
                     " is not stored here (never sent, or evicted from the cache, or this replica restarted): "
                     "POST its definition to /v1/aircraft again, or send it inline as \"aircraft\"",
                 pointer);
}

namespace {

// If-None-Match: "*" or a comma-separated list of entity tags, compared
// weakly (W/"x" matches "x").
bool etag_matches(std::string_view header, const std::string& id) {
  size_t start = 0;
  while (start < header.size()) {
    size_t end = header.find(',', start);
    if (end == std::string_view::npos) end = header.size();
    std::string_view tag = header.substr(start, end - start);
    while (!tag.empty() && tag.front() == ' ') tag.remove_prefix(1);
    while (!tag.empty() && tag.back() == ' ') tag.remove_suffix(1);
    if (tag.substr(0, 2) == "W/") tag.remove_prefix(2);
    if (tag == "*" || tag == "\"" + id + "\"" || tag == id) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

AccuracyOptions read_accuracy(ObjectReader& r) {
  return r.has("accuracy") ? parse_accuracy(r.raw("accuracy"), "/accuracy") : AccuracyOptions{};
}

Service::Service(ServiceConfig config) : config_(config), impl_(std::make_shared<Impl>(config)) {
  AircraftDefinition sample = reference::sample_aircraft();
  auto stored = std::make_shared<StoredAircraft>();
  stored->id = sample_aircraft_id;
  stored->canonical = canonical_json(sample);
  stored->aircraft = Aircraft::build(std::move(sample));
  stored->builtin = true;
  impl_->builtins[stored->id] = stored;
  impl_->builtin_ids.push_back(stored->id);
  // The same definition posted by a client finds the built-in under its hash.
  auto by_hash = std::make_shared<StoredAircraft>(*stored);
  by_hash->id = aircraft_id(stored->aircraft->definition());
  impl_->builtins[by_hash->id] = by_hash;
}

Response problem_response(const Problem& p) {
  json body{{"type", "urn:milstol:problem:" + p.type},
            {"title", p.title},
            {"status", p.status},
            {"detail", p.detail}};
  if (!p.pointer.empty()) body["pointer"] = p.pointer;
  if (p.line > 0) body["line"] = p.line;
  Response r;
  r.status = p.status;
  r.content_type = "application/problem+json";
  r.body = dump_text(body);
  return r;
}

Response Service::post_aircraft(std::string_view body) {
  const json j = parse_request_body(body, {config_.max_json_depth, config_.max_json_values});
  bool created = false;
  const auto stored = impl_->store(parse_aircraft(j, ""), "", &created);
  // Larger than the whole store: it was not kept, and its id would be
  // unknown on the next request. (Being evicted later by other aircraft is
  // the normal 404 case.)
  if (!stored->builtin && footprint_bytes(*stored) > config_.aircraft_cache_bytes)
    throw Problem(507, "store-too-small", "The aircraft store cannot hold this definition",
                  "the definition needs about " + std::to_string(footprint_bytes(*stored)) +
                      " bytes; this replica's aircraft store holds " +
                      std::to_string(config_.aircraft_cache_bytes) +
                      " (MILSTOL_AIRCRAFT_CACHE_BYTES): send it inline with each request instead");
  Response r = json_response(created ? 201 : 200, json{{"id", stored->id},
                                                       {"created", created},
                                                       {"href", "/v1/aircraft/" + stored->id}});
  r.headers.emplace_back("Location", "/v1/aircraft/" + stored->id);
  r.headers.emplace_back("ETag", "\"" + stored->id + "\"");
  return r;
}

Response Service::get_aircraft(const std::string& id, std::string_view if_none_match) {
  const auto stored = impl_->find(id);
  if (!stored) throw unknown_aircraft(id, "");
  const std::string etag = "\"" + stored->id + "\"";
  Response r;
  r.headers.emplace_back("ETag", etag);
  r.headers.emplace_back("Cache-Control", "public, max-age=31536000, immutable");
  if (etag_matches(if_none_match, stored->id)) {
    r.status = 304;
    r.content_type.clear();
    return r;
  }
  r.body = stored->canonical;
  return r;
}

Response Service::list_aircraft() const {
  json builtins = json::array();
  for (const std::string& id : impl_->builtin_ids) {
    const auto& a = impl_->builtins.at(id);
    builtins.push_back({{"id", id},
                        {"content_id", aircraft_id(a->aircraft->definition())},
                        {"name", a->aircraft->definition().name},
                        {"href", "/v1/aircraft/" + id}});
  }
  json stored = json::array();
  for (const std::string& id : impl_->aircraft.keys()) stored.push_back(id);
  return json_response(200, json{{"builtin", builtins}, {"stored", stored}});
}

namespace {

struct PhaseRequest {
  std::shared_ptr<const StoredAircraft> aircraft;
  Conditions conditions;
  HistoryOptions history;
  AccuracyOptions accuracy;
};

PhaseRequest read_common(Service::Impl& impl, ObjectReader& r, const std::string& path_id) {
  PhaseRequest p;
  p.aircraft = impl.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  p.conditions = parse_conditions(r.raw("conditions"), "/conditions");
  if (r.has("options")) p.history = parse_history_options(r.raw("options"), "/options");
  p.accuracy = read_accuracy(r);
  return p;
}

Response phase_response(const PhaseRequest& p, const json& rules, const std::string& result, bool hit) {
  std::string body = dump_text(json{{"aircraft_id", p.aircraft->id},
                          {"accuracy", to_json(p.accuracy)},
                          {"conditions", to_json(p.conditions)},
                          {"rules", rules}});
  body.pop_back();  // splice the cached result in without parsing it again
  body += ",\"result\":" + result + "}";
  Response r;
  r.body = std::move(body);
  r.headers.emplace_back("X-Cache", hit ? "hit" : "miss");
  return r;
}

}  // namespace

Response Service::takeoff(std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, {config_.max_json_depth, config_.max_json_values});
  ObjectReader r(j, "");
  PhaseRequest p = read_common(*impl_, r, path_id);
  if (!r.has("rules")) throw invalid_field("/rules", "is required (at least \"vmcg_kt\")");
  const TakeoffRules rules = parse_takeoff_rules(r.raw("rules"), "/rules");
  r.finish();
  bool hit = false;
  const json rules_json = to_json(rules);
  const Impl::Request q{*p.aircraft, p.history, impl_->deadline(), p.accuracy};
  const auto result = impl_->takeoff_result(q, p.conditions, rules, dump_text(rules_json), &hit);
  return phase_response(p, rules_json, *result, hit);
}

Response Service::landing(std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, {config_.max_json_depth, config_.max_json_values});
  ObjectReader r(j, "");
  PhaseRequest p = read_common(*impl_, r, path_id);
  const LandingRules rules = r.has("rules") ? parse_landing_rules(r.raw("rules"), "/rules") : LandingRules{};
  r.finish();
  bool hit = false;
  const json rules_json = to_json(rules);
  const Impl::Request q{*p.aircraft, p.history, impl_->deadline(), p.accuracy};
  const auto result = impl_->landing_result(q, p.conditions, rules, dump_text(rules_json), &hit);
  return phase_response(p, rules_json, *result, hit);
}

void validate_axis(const std::vector<double>& values, const std::string& pointer,
                   const std::function<Conditions(double)>& make) {
  for (size_t i = 0; i < values.size(); ++i) {
    try {
      validate(make(values[i]));
    } catch (const InvalidInput& e) {
      throw invalid_field(pointer + "/" + std::to_string(i), e.rule());
    }
  }
}

Grid read_grid_axes(ObjectReader& r, HeadwindInput headwind) {
  Grid g;
  constexpr size_t max_axis = 1000;
  g.weights_lb = r.numbers("weights_lb", true, max_axis);
  g.altitudes_ft = r.has("runway_altitudes_ft") ? r.numbers("runway_altitudes_ft", true, max_axis)
                                                : std::vector<double>{0.0};
  if (headwind == HeadwindInput::single) g.headwinds_kt = {r.number("headwind_kt", 0.0)};
  else g.headwinds_kt = r.has("headwinds_kt") ? r.numbers("headwinds_kt", true, max_axis) : std::vector<double>{0.0};
  if (r.has("atmospheres")) {
    const json& list = r.raw("atmospheres");
    if (!list.is_array() || list.size() > 20)
      throw invalid_field("/atmospheres", "must be an array of at most 20 atmospheres");
    for (size_t i = 0; i < list.size(); ++i)
      g.atmospheres.push_back(parse_atmosphere(list[i], "/atmospheres/" + std::to_string(i)));
  } else {
    g.atmospheres.push_back({});
  }
  for (const char* axis : {"weights_lb", "runway_altitudes_ft", "headwinds_kt", "atmospheres"}) {
    const bool empty = (std::string(axis) == "weights_lb" && g.weights_lb.empty()) ||
                       (std::string(axis) == "runway_altitudes_ft" && g.altitudes_ft.empty()) ||
                       (std::string(axis) == "headwinds_kt" && g.headwinds_kt.empty()) ||
                       (std::string(axis) == "atmospheres" && g.atmospheres.empty());
    if (empty) throw invalid_field("/" + std::string(axis), "must not be empty");
  }
  if (r.has("takeoff_rules")) g.takeoff = parse_takeoff_rules(r.raw("takeoff_rules"), "/takeoff_rules");
  if (r.has("landing_rules")) g.landing = parse_landing_rules(r.raw("landing_rules"), "/landing_rules");
  if (!g.takeoff && !g.landing)
    throw invalid_field("/takeoff_rules", "give \"takeoff_rules\", \"landing_rules\" or both");
  return g;
}

void check_grid_size(size_t cases, size_t max_cases, const std::string& how) {
  if (cases > max_cases)
    throw Problem(422, "grid-too-large", "The grid has more cases than this service solves in one request",
                  "/weights_lb: the grid has " + std::to_string(cases) + " cases" + how + "; at most " +
                      std::to_string(max_cases) + " (split it into several requests)",
                  "/weights_lb");
}

void validate_grid_axes(const Grid& g, HeadwindInput headwind) {
  validate_axis(g.weights_lb, "/weights_lb", [](double w) { return Conditions{w, 0, 0, {}}; });
  if (headwind == HeadwindInput::single) {
    try {
      validate(Conditions{1000, 0, g.headwinds_kt.front(), {}});
    } catch (const InvalidInput& e) {
      throw invalid_field("/headwind_kt", e.rule());
    }
  } else {
    validate_axis(g.headwinds_kt, "/headwinds_kt", [](double v) { return Conditions{1000, 0, v, {}}; });
  }
  for (const AtmosphereSpec& atm : g.atmospheres)
    validate_axis(g.altitudes_ft, "/runway_altitudes_ft", [&](double h) { return Conditions{1000, h, 0, atm}; });
}

void parallel_for(size_t n, unsigned threads, const std::function<void(size_t)>& work) {
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(n)));
  if (threads == 1) {
    for (size_t i = 0; i < n; ++i) work(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (size_t i = next++; i < n; i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

namespace {

Grid read_grid(ObjectReader& r, size_t max_cases) {
  Grid g = read_grid_axes(r, HeadwindInput::axis);
  check_grid_size(g.size(), max_cases, "");
  validate_grid_axes(g, HeadwindInput::axis);
  return g;
}

}  // namespace

namespace {

// Solves every case of the grid (or finds it cached) and writes the cases
// array, splicing each cached result in as it is.
std::string solve_grid(Service::Impl& impl, const StoredAircraft& a, const Grid& g, const AccuracyOptions& accuracy,
                       std::chrono::steady_clock::time_point deadline, unsigned threads, size_t* hits) {
  struct Case {
    Conditions conditions;
    std::shared_ptr<const std::string> takeoff, landing;
  };
  std::vector<Case> cases;
  cases.reserve(g.size());
  for (const AtmosphereSpec& atm : g.atmospheres)
    for (double wind : g.headwinds_kt)
      for (double h : g.altitudes_ft)
        for (double w : g.weights_lb) cases.push_back({Conditions{w, h, wind, atm}, nullptr, nullptr});
  const std::string takeoff_rules = g.takeoff ? dump_text(to_json(*g.takeoff)) : "";
  const std::string landing_rules = g.landing ? dump_text(to_json(*g.landing)) : "";
  std::atomic<size_t> hit_count{0};
  const HistoryOptions no_history;
  const Service::Impl::Request q{a, no_history, deadline, accuracy};
  parallel_for(cases.size(), threads, [&](size_t i) {
    bool hit = false;
    if (g.takeoff) {
      cases[i].takeoff = impl.takeoff_result(q, cases[i].conditions, *g.takeoff, takeoff_rules, &hit);
      hit_count += hit;
    }
    if (g.landing) {
      cases[i].landing = impl.landing_result(q, cases[i].conditions, *g.landing, landing_rules, &hit);
      hit_count += hit;
    }
  });
  *hits += hit_count;
  std::string out = "[";
  for (const Case& c : cases) {
    if (out.size() > 1) out += ',';
    std::string item = dump_text(to_json(c.conditions));
    item.pop_back();
    if (c.takeoff) item += ",\"takeoff\":" + *c.takeoff;
    if (c.landing) item += ",\"landing\":" + *c.landing;
    out += item + '}';
  }
  return out + "]";
}

}  // namespace

Response Service::matrix(std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, {config_.max_json_depth, config_.max_json_values});
  ObjectReader r(j, "");
  const auto aircraft = impl_->resolve(r, path_id);
  const Grid g = read_grid(r, config_.max_grid_cases);
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  size_t hits = 0;
  json head{{"aircraft_id", aircraft->id}, {"accuracy", to_json(accuracy)}, {"count", g.size()}};
  if (g.takeoff) head["takeoff_rules"] = to_json(*g.takeoff);
  if (g.landing) head["landing_rules"] = to_json(*g.landing);
  Response resp;
  resp.body = dump_text(head);
  resp.body.pop_back();
  resp.body += ",\"cases\":" + solve_grid(*impl_, *aircraft, g, accuracy, impl_->deadline(), impl_->threads(), &hits) + "}";
  resp.headers.emplace_back("X-Cache-Hits", std::to_string(hits));
  return resp;
}

namespace {

// A deck is card text: a byte outside UTF-8 is refused with its line and
// column before the reader sees it.
void require_utf8_deck(std::string_view body) {
  const auto bad = first_invalid_utf8(body);
  if (!bad) return;
  const size_t line_start = body.rfind('\n', *bad == 0 ? 0 : *bad - 1);
  const size_t column = *bad - (line_start == std::string_view::npos || *bad == 0 ? 0 : line_start + 1) + 1;
  const int line = 1 + static_cast<int>(std::count(body.begin(), body.begin() + static_cast<long>(*bad), '\n'));
  Problem p(400, "invalid-utf8", "The deck is not UTF-8 text",
            "deck line " + std::to_string(line) + " column " + std::to_string(column) + ": byte " +
                quoted_for_message(body.substr(*bad, 1)) + " is not valid UTF-8 (a deck is ASCII or UTF-8 text)");
  p.line = line;
  throw p;
}

}  // namespace

Response Service::deck(std::string_view body) {
  require_utf8_deck(body);
  // One deadline for the whole deck, as for every other route.
  const auto deadline = impl_->deadline();
  deck::Deck d;
  try {
    d = deck::read_deck(body);
  } catch (const deck::DeckError& e) {
    Problem p(422, "deck-syntax", "The input deck could not be read", e.what());
    p.line = e.line();
    throw p;
  }
  size_t total = 0;
  for (const deck::DeckRun& run : d.runs) total += run.weights_lb.size() * run.runway_altitudes_ft.size();
  if (total > config_.max_grid_cases)
    throw Problem(422, "grid-too-large", "The deck asks for more cases than this service solves in one request",
                  "the deck has " + std::to_string(total) + " cases; at most " + std::to_string(config_.max_grid_cases));
  json runs = json::array();
  size_t hits = 0;
  for (size_t i = 0; i < d.runs.size(); ++i) {
    const deck::DeckRun& run = d.runs[i];
    const std::string where = "/runs/" + std::to_string(i);
    std::shared_ptr<const StoredAircraft> stored;
    try {
      stored = impl_->store(run.aircraft, where + "/aircraft");
    } catch (Problem& p) {
      p.detail = "deck line " + std::to_string(run.line) + ": " + p.detail;
      p.line = run.line;
      throw;
    }
    Grid g;
    g.weights_lb = run.weights_lb;
    g.altitudes_ft = run.runway_altitudes_ft;
    g.headwinds_kt = {run.headwind_kt};
    g.atmospheres = {run.atmosphere};
    const bool is_takeoff = run.kind == deck::DeckRun::Kind::takeoff;
    if (is_takeoff) g.takeoff = run.takeoff_rules;
    else g.landing = run.landing_rules;
    try {
      if (g.takeoff) validate(*g.takeoff);
      if (g.landing) validate(*g.landing);
      for (double h : g.altitudes_ft)
        for (double w : g.weights_lb) validate(Conditions{w, h, run.headwind_kt, run.atmosphere});
    } catch (const InvalidInput& e) {
      Problem p = invalid_field(where + "/" + e.field(), e.rule());
      p.detail = "deck line " + std::to_string(run.line) + ": " + p.detail;
      p.line = run.line;
      throw p;
    }
    json item{{"kind", is_takeoff ? "takeoff" : "landing"}, {"line", run.line}, {"aircraft_id", stored->id}};
    item[is_takeoff ? "takeoff_rules" : "landing_rules"] =
        is_takeoff ? to_json(run.takeoff_rules) : to_json(run.landing_rules);
    item["cases"] = json::parse(solve_grid(*impl_, *stored, g, AccuracyOptions{}, deadline, 1, &hits));
    runs.push_back(std::move(item));
  }
  return json_response(200, json{{"engine_id", d.engine_id},
                                 {"titles", {d.title1, d.title2}},
                                 {"runs", runs}});
}

ServiceStats Service::stats() const {
  return {impl_->aircraft.stats(),         impl_->results.stats(),        impl_->solves_takeoff.load(),
          impl_->solves_landing.load(),    impl_->balance_iterations.load(), impl_->stall_iterations.load(),
          impl_->not_converged.load()};
}

}  // namespace milstol::api
