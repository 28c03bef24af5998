#pragma once
// Reader of original MILSTOL input decks: the CDC Fortran namelist cards of
// the 1973 report (AFFDL-TR-73-21 Vol III Book 2, Tables 4-1 to 4-7), read the
// way PROGRAM MILSTOL read them (namelist MAIN, then INSEQ, then EXSEQ), into
// the core's types. It reports syntax and structure errors with a line
// number; the physics is checked later by the core's validate(). See
// docs/deck-format.md. It depends on the core only (no JSON, no HTTP).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "milstol/aircraft.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/conditions.hpp"

namespace milstol::deck {

// Caps on what a deck may ask for; past them read_deck throws DeckError.
inline constexpr std::size_t max_deck_characters = 1'000'000;
inline constexpr std::size_t max_deck_runs = 100;
inline constexpr std::size_t max_sequence_entries = 8;  // INSEQ, EXSEQ
inline constexpr std::size_t max_matrix_entries = 10;   // NWT, NHF (WTL, HFL)
inline constexpr std::size_t max_array_values = 10'000;  // XC, CLA, VKS, ...

// One EXSEQ entry 5 (takeoff) or 6 (landing): the whole matrix of runway
// altitudes (outer) by weights (inner) with everything in force at that point.
struct DeckRun {
  enum class Kind { takeoff, landing };
  Kind kind = Kind::takeoff;
  int line = 0;  // the line of the namelist MAIN that started the case
  AircraftDefinition aircraft;
  std::vector<double> weights_lb;           // WTL(1..NWT)
  std::vector<double> runway_altitudes_ft;  // HFL(1..NHF)
  double headwind_kt = 0.0;                 // VWK
  AtmosphereSpec atmosphere;                // IATM, TEMP
  TakeoffRules takeoff_rules;               // TAKEOF1 (and DFLP)
  LandingRules landing_rules;               // LAND1 (and DFLP)
};

struct Deck {
  std::string engine_id;  // title card 1, columns 2-20 (the last cards read)
  std::string title1;     // title card 1, columns 21-80
  std::string title2;     // title card 2, columns 1-80
  std::vector<DeckRun> runs;
};

// A deck that cannot be read. what() is "line N: message".
class DeckError : public std::runtime_error {
 public:
  DeckError(int line, const std::string& message);
  int line() const noexcept { return line_; }  // 1-based
  const std::string& message() const noexcept { return message_; }  // without "line N: "

 private:
  int line_;
  std::string message_;
};

Deck read_deck(std::string_view text);

// One aircraft for the whole deck: tables, geometry and name from the last
// run; takeoff_limits from the last takeoff run, landing_limits from the last
// landing run (from the last run when the deck has none of that kind).
// Throws DeckError (line 1) when the deck has no runs.
AircraftDefinition merged_aircraft(const Deck& deck);

}  // namespace milstol::deck
