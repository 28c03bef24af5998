// Original input decks: POST /v1/decks runs every takeoff and landing a deck
// asks for (the reader is the deck library, milstol::deck).
#include "milstol/api/service.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "grid_axes.hpp"
#include "grid_cases.hpp"
#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/deck/deck_reader.hpp"
#include "milstol/errors.hpp"
#include "service_state.hpp"
#include "spliced_json.hpp"

namespace milstol::api {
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

deck::Deck read_deck_text(std::string_view body) {
  try {
    return deck::read_deck(body);
  } catch (const deck::DeckError& e) {
    Problem p(422, "deck-syntax", "The input deck could not be read", e.what());
    p.line = e.line();
    throw p;
  }
}

void check_deck_size(const deck::Deck& d, size_t max_cases) {
  size_t total = 0;
  for (const deck::DeckRun& run : d.runs) total += run.weights_lb.size() * run.runway_altitudes_ft.size();
  if (total > max_cases)
    throw Problem(422, "grid-too-large", "The deck asks for more cases than this service solves in one request",
                  "the deck has " + std::to_string(total) + " cases; at most " + std::to_string(max_cases));
}

// A problem with a run of the deck, said with the deck line of its MAIN.
Problem at_deck_line(Problem p, int line) {
  p.detail = "deck line " + std::to_string(line) + ": " + p.detail;
  p.line = line;
  return p;
}

// One run of the deck as the grid of its weights by runway altitudes.
Grid run_grid(const deck::DeckRun& run) {
  Grid g;
  g.weights_lb = run.weights_lb;
  g.altitudes_ft = run.runway_altitudes_ft;
  g.headwinds_kt = {run.headwind_kt};
  g.atmospheres = {run.atmosphere};
  if (run.kind == deck::DeckRun::Kind::takeoff) g.takeoff = run.takeoff_rules;
  else g.landing = run.landing_rules;
  return g;
}

// The core's rules for every case of the run, with the field named under `where`.
void validate_run(const deck::DeckRun& run, const Grid& g, const std::string& where) {
  try {
    if (g.takeoff) validate(*g.takeoff);
    if (g.landing) validate(*g.landing);
    for (double h : g.altitudes_ft)
      for (double w : g.weights_lb) validate(Conditions{w, h, run.headwind_kt, run.atmosphere});
  } catch (const InvalidInput& e) {
    throw at_deck_line(invalid_field(where + "/" + e.field(), e.rule()), run.line);
  }
}

// A run solved: its members but the cases, and its cases.
struct SolvedRun {
  json head;
  std::vector<GridCase> cases;
};

// A run's cases, each object's members in key order (the conditions', then
// "takeoff" or "landing"), each result spliced in as it is.
void write_cases(std::string& out, const std::vector<GridCase>& cases) {
  out += '[';
  for (size_t i = 0; i < cases.size(); ++i) {
    if (i > 0) out += ',';
    const GridCase& c = cases[i];
    KeyOrderedObject item;
    item.add_members_of(c.conditions_json);
    if (c.takeoff) item.add("takeoff", *c.takeoff);
    if (c.landing) item.add("landing", *c.landing);
    item.finish_into(out);
  }
  out += ']';
}

void write_runs(std::string& out, const std::vector<SolvedRun>& runs) {
  out += '[';
  for (size_t i = 0; i < runs.size(); ++i) {
    if (i > 0) out += ',';
    KeyOrderedObject()
        .add_members(runs[i].head)
        .add_written("cases", [&cases = runs[i].cases](std::string& o) { write_cases(o, cases); })
        .finish_into(out);
  }
  out += ']';
}

// About the answer's size, for room made at once: its cases' text and a
// little for each run's and each case's own members.
size_t answer_bytes(const std::vector<SolvedRun>& runs) {
  size_t bytes = 1024;
  for (const SolvedRun& run : runs) {
    bytes += 1024;
    for (const GridCase& c : run.cases)
      bytes += c.conditions_json.size() + (c.takeoff ? c.takeoff->size() : 0) + (c.landing ? c.landing->size() : 0) + 32;
  }
  return bytes;
}

}  // namespace

Response Service::deck(std::string_view body) {
  require_utf8_deck(body);
  // One deadline for the whole deck, as for every other route.
  const auto deadline = state_->deadline();
  const deck::Deck d = read_deck_text(body);
  check_deck_size(d, state_->config.max_grid_cases);
  // The answer is one JSON document with every object's members in key
  // order, the cases' results spliced in without being parsed again, and
  // written once, in place.
  std::vector<SolvedRun> runs;
  runs.reserve(d.runs.size());
  size_t hits = 0;
  for (size_t i = 0; i < d.runs.size(); ++i) {
    const deck::DeckRun& run = d.runs[i];
    const std::string where = "/runs/" + std::to_string(i);
    std::shared_ptr<const StoredAircraft> stored;
    try {
      stored = state_->aircraft.store(run.aircraft, where + "/aircraft");
    } catch (const Problem& p) {
      throw at_deck_line(p, run.line);
    }
    const Grid g = run_grid(run);
    validate_run(run, g, where);
    const bool is_takeoff = run.kind == deck::DeckRun::Kind::takeoff;
    json head{{"kind", is_takeoff ? "takeoff" : "landing"}, {"line", run.line}, {"aircraft_id", stored->id}};
    head[is_takeoff ? "takeoff_rules" : "landing_rules"] =
        is_takeoff ? to_json(run.takeoff_rules) : to_json(run.landing_rules);
    runs.push_back({std::move(head), solve_grid_cases(*state_, *stored, g, AccuracyOptions{}, deadline, 1, &hits)});
  }
  Response r;
  r.body.reserve(answer_bytes(runs));
  KeyOrderedObject()
      .add_members(json{{"engine_id", d.engine_id}, {"titles", {d.title1, d.title2}}})
      .add_written("runs", [&runs](std::string& out) { write_runs(out, runs); })
      .finish_into(r.body);
  return r;
}

}  // namespace milstol::api
