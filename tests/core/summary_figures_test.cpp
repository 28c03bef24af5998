// The solver's speed-ups change no result: every summary figure of the runs
// in tests/support/summary_figures.cpp against the figures the code before
// them printed (tests/data/summary-figures.txt, from commit 72459fb).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "summary_figures.hpp"

using namespace milstol::fixtures;

namespace {

constexpr double relative_tolerance = 1e-12;

std::vector<Figure> before() {
  std::ifstream in(MILSTOL_TEST_DATA_DIR "/summary-figures.txt");
  if (!in) throw std::runtime_error("cannot open tests/data/summary-figures.txt");
  return read_figures(in);
}

bool same_number(double now, double then) {
  if (std::isnan(then)) return std::isnan(now);
  if (then == 0.0 || std::isinf(then)) return now == then;
  return std::abs(now - then) <= relative_tolerance * std::abs(then);
}

TEST(SummaryFigures, EveryFigureIsWhatTheCodeBeforeGave) {
  const std::vector<Figure> then = before();
  const std::vector<Figure> now = summary_figures();
  ASSERT_GT(then.size(), 1000u);
  ASSERT_EQ(now.size(), then.size());
  size_t numbers = 0, bit_identical = 0;
  for (size_t i = 0; i < now.size(); ++i) {
    ASSERT_EQ(now[i].key, then[i].key) << "figure " << i;
    ASSERT_EQ(now[i].numeric, then[i].numeric) << now[i].key;
    if (!now[i].numeric) {
      EXPECT_EQ(now[i].text, then[i].text) << now[i].key;
      continue;
    }
    ++numbers;
    EXPECT_TRUE(same_number(now[i].number, then[i].number))
        << now[i].key << ": " << now[i].number << " now, " << then[i].number << " before";
    if (now[i].number == then[i].number || (std::isnan(now[i].number) && std::isnan(then[i].number)))
      ++bit_identical;
  }
  RecordProperty("numbers", static_cast<int>(numbers));
  RecordProperty("bit_identical", static_cast<int>(bit_identical));
}

TEST(SummaryFigures, TheFileRoundTrips) {
  const std::vector<Figure> figures = {{"a/b", true, 0.1 + 0.2, {}}, {"a/c", false, 0, "balanced"},
                                       {"a/d", true, -1.2345678901234567e-300, {}}};
  std::stringstream text;
  write_figures(text, figures);
  const std::vector<Figure> back = read_figures(text);
  ASSERT_EQ(back.size(), figures.size());
  EXPECT_EQ(back[0].number, 0.1 + 0.2);
  EXPECT_EQ(back[1].text, "balanced");
  EXPECT_EQ(back[2].number, -1.2345678901234567e-300);
}

}  // namespace
