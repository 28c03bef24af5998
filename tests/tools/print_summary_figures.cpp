// Prints the summary figures of tests/support/summary_figures.cpp, the
// contents of tests/data/summary-figures.txt when built against the solver
// whose figures the data file is to hold.
#include <iostream>

#include "summary_figures.hpp"

int main() {
  std::cout << "# Summary figures of the runs in tests/support/summary_figures.cpp, printed by\n"
               "# milstol_print_summary_figures. Compared by tests/core/summary_figures_test.cpp.\n";
  milstol::fixtures::write_figures(std::cout, milstol::fixtures::summary_figures());
  return 0;
}
