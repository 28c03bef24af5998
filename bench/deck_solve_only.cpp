// The CLI's baseline in bench/compare.sh: a whole process that reads a deck
// and solves its cases with the core, no JSON, no service; timed by wall
// clock as `milstol deck` is, so that the two are measured alike (a fresh
// process, its heap growing as it goes).
//   milstol-deck-solve-only DECK.txt   prints the cases solved
#include <fstream>
#include <iostream>
#include <iterator>

#include "milstol/deck/deck_reader.hpp"
#include "milstol/solver.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: milstol-deck-solve-only DECK.txt\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 1;
  }
  const milstol::deck::Deck d = milstol::deck::read_deck(std::string(std::istreambuf_iterator<char>(in), {}));
  size_t solved = 0;
  for (const milstol::deck::DeckRun& run : d.runs) {
    const auto aircraft = milstol::Aircraft::build(run.aircraft);
    for (double h : run.runway_altitudes_ft)
      for (double w : run.weights_lb) {
        const milstol::Conditions c{w, h, run.headwind_kt, run.atmosphere};
        if (run.kind == milstol::deck::DeckRun::Kind::takeoff) milstol::solve_takeoff(*aircraft, c, run.takeoff_rules);
        else milstol::solve_landing(*aircraft, c, run.landing_rules);
        ++solved;
      }
  }
  std::cout << solved << " cases solved\n";
  return 0;
}
