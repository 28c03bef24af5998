// PROGRAM MILSTOL over a deck (docs/deck-format.md). The reader's layers,
// each in a file of its own: the card text (cards.hpp); the namelist
// dictionary and the store of every value read (namelists.hpp); the lexer of
// one group's body (group_lexer.hpp); the parser of its assignments
// (group_parser.hpp); the store as the core's types (core_mapping.hpp); and
// here the executive, which follows MAIN, INSEQ and EXSEQ and records a
// DeckRun for every EXSEQ 5 (takeoff) and 6 (landing).
#include "milstol/deck/deck_reader.hpp"

#include <optional>
#include <string_view>
#include <utility>

#include "cards.hpp"
#include "core_mapping.hpp"
#include "group_lexer.hpp"
#include "group_parser.hpp"
#include "namelists.hpp"

namespace milstol::deck {

DeckError::DeckError(int line, const std::string& message)
    : std::runtime_error("line " + std::to_string(line) + ": " + message), line_(line), message_(message) {}

namespace {

// PROGRAM MILSTOL: read MAIN; read what INSEQ lists until its 7; execute
// EXSEQ (5 takeoff, 6 landing, 7 next MAIN, 8 end of job).
class DeckReader {
 public:
  explicit DeckReader(std::string_view text) : lines_(text) {}

  Deck read() {
    std::optional<int> main_line = read_group(main_group);
    while (main_line) {
      if (!read_inputs(*main_line)) break;
      if (!execute(*main_line)) break;
      main_line = read_group_if_any(main_group);
    }
    return std::move(deck_);
  }

 private:
  // INSEQ; false when it says 8, the end of the job.
  bool read_inputs(int main_line) {
    const std::vector<double> inseq = store_.values(main_group, "INSEQ");
    for (std::size_t i = 0; i < inseq.size(); ++i) {
      switch (const int code = static_cast<int>(inseq[i])) {
        case 2: read_title_cards(); break;
        case 3: read_group(aero_group); break;
        case 4: read_group(thrust_group); break;
        case 5: read_group(takeoff_group); break;
        case 6: read_group(landing_group); break;
        case 7: return true;
        case 8: return false;
        default: throw sequence_error(main_line, "INSEQ", i, code);
      }
    }
    throw DeckError(main_line, "error in namelist MAIN, INSEQ or EXSEQ: INSEQ has no 7 to end the input");
  }

  // EXSEQ; true when it says 7 (read the next MAIN).
  bool execute(int main_line) {
    const std::vector<double> exseq = store_.values(main_group, "EXSEQ");
    for (std::size_t i = 0; i < exseq.size(); ++i) {
      switch (const int code = static_cast<int>(exseq[i])) {
        case 5: record_run(DeckRun::Kind::takeoff, main_line); break;
        case 6: record_run(DeckRun::Kind::landing, main_line); break;
        case 7: return true;
        case 8: return false;
        default: throw sequence_error(main_line, "EXSEQ", i, code);
      }
    }
    return false;  // EXSEQ ran out: the job ends
  }

  static DeckError sequence_error(int line, const char* sequence, std::size_t index, int code) {
    return DeckError(line, "error in namelist MAIN, INSEQ or EXSEQ: " + std::string(sequence) + "(" +
                               std::to_string(index + 1) + ") = " + std::to_string(code));
  }

  void record_run(DeckRun::Kind kind, int main_line) {
    if (deck_.runs.size() == max_deck_runs)
      throw DeckError(main_line, "the deck asks for more than " + std::to_string(max_deck_runs) + " runs");
    DeckRun run;
    run.kind = kind;
    run.line = main_line;
    run.aircraft = aircraft_from(store_, name_);
    run.weights_lb = store_.first(main_group, "WTL", static_cast<std::size_t>(store_.integer(main_group, "NWT")));
    run.runway_altitudes_ft =
        store_.first(main_group, "HFL", static_cast<std::size_t>(store_.integer(main_group, "NHF")));
    run.headwind_kt = store_.real(main_group, "VWK");
    run.atmosphere = atmosphere_from(store_);
    run.takeoff_rules = takeoff_rules_from(store_);
    run.landing_rules = landing_rules_from(store_);
    deck_.runs.push_back(std::move(run));
  }

  // SKIP: two cards read as they stand.
  void read_title_cards() {
    const std::string_view card1 = take_title_card(1);
    const std::string_view card2 = take_title_card(2);
    deck_.engine_id = trim(columns(card1, 2, 20));
    deck_.title1 = trim(columns(card1, 21, 80));
    deck_.title2 = trim(columns(card2, 1, 80));
    name_ = trim(columns(card1, 1, 80));
  }

  std::string_view take_title_card(int number) {
    const std::string which = "title card " + std::to_string(number);
    if (next_line_ >= lines_.size()) throw DeckError(lines_.last_number(), "missing " + which + ": the deck ends");
    const std::string_view card = lines_[next_line_];
    if (const std::optional<GroupStart> start = group_start(card))
      throw DeckError(number_of(next_line_), "missing " + which + ": found namelist " + start->name);
    ++next_line_;
    return card;
  }

  int read_group(const GroupSpec& group) {
    const std::optional<int> line = read_group_if_any(group);
    if (!line)
      throw DeckError(lines_.last_number(),
                      "expected namelist " + std::string(group.name) + ", found the end of the deck");
    return *line;
  }

  // Reads the next group, which must be `group`; its first line, or nothing
  // when the deck ends first.
  std::optional<int> read_group_if_any(const GroupSpec& group) {
    while (next_line_ < lines_.size() && is_comment_or_blank(lines_[next_line_])) ++next_line_;
    if (next_line_ >= lines_.size()) return std::nullopt;
    const int line = number_of(next_line_);
    const std::optional<GroupStart> start = group_start(lines_[next_line_]);
    const std::string expected = "expected namelist " + std::string(group.name);
    if (!start)
      throw DeckError(line, expected + ", found '" + std::string(trim(lines_[next_line_]).substr(0, 20)) + "'");
    if (find_group(start->name) == nullptr) throw DeckError(line, "unknown namelist " + start->name);
    if (start->name != group.name) throw DeckError(line, expected + ", found namelist " + start->name);

    GroupLexer lexer(lines_, next_line_, start->end_column, group.name, line);
    GroupParser(lexer, group, line, store_).read();
    next_line_ = lexer.next_line_index();
    check_lengths(store_, group, line);
    return line;
  }

  DeckLines lines_;
  std::size_t next_line_ = 0;
  VariableStore store_;
  std::string name_;  // title card 1
  Deck deck_;
};

}  // namespace

Deck read_deck(std::string_view text) {
  if (text.size() > max_deck_characters)
    throw DeckError(line_at(text, max_deck_characters),
                    "the deck is longer than " + std::to_string(max_deck_characters) + " characters");
  return DeckReader(text).read();
}

AircraftDefinition merged_aircraft(const Deck& deck) {
  if (deck.runs.empty()) throw DeckError(1, "the deck has no takeoff or landing run");
  AircraftDefinition merged = deck.runs.back().aircraft;
  for (const DeckRun& run : deck.runs) {
    if (run.kind == DeckRun::Kind::takeoff) merged.takeoff_limits = run.aircraft.takeoff_limits;
    if (run.kind == DeckRun::Kind::landing) merged.landing_limits = run.aircraft.landing_limits;
  }
  return merged;
}

}  // namespace milstol::deck
