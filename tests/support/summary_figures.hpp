#pragma once
// Every summary figure of a fixed set of runs (the sample, each configuration,
// flaps on and between table breakpoints, seeded random conditions, both
// accuracy modes), as text lines that a data file can hold. The solver's
// speed-ups are held to these figures as the code before them printed them
// (tests/data/summary-figures.txt, tests/core/summary_figures_test.cpp).
#include <iosfwd>
#include <string>
#include <vector>

namespace milstol::fixtures {

// One figure of one run. `key` is "<case>/<field>". Numbers are compared
// within a relative tolerance; statuses, counts and warnings exactly.
struct Figure {
  std::string key;
  bool numeric = false;
  double number = 0;
  std::string text;  // when not numeric
};

// Runs every case and returns its figures, in a fixed order.
std::vector<Figure> summary_figures();

// One line per figure: "N <key> <%.17g>" or "T <key> <text>".
void write_figures(std::ostream& out, const std::vector<Figure>& figures);
// Reads what write_figures wrote; lines starting with '#' are comments.
// Throws std::runtime_error on a line it cannot read.
std::vector<Figure> read_figures(std::istream& in);

}  // namespace milstol::fixtures
