// The time history on the wire: the columns form carries the rows' values
// transposed, with units; fewer digits round each value and nothing else;
// what each form costs per step.
#include <gtest/gtest.h>

#include <cmath>

#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;
using namespace milstol::api;

namespace {

json history_of(const HistoryOptions& options) {
  static const auto aircraft = Aircraft::build(reference::sample_aircraft());
  SolveOptions solve;
  solve.record_history = true;
  const TakeoffResult r =
      solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules(), solve);
  return to_json(r, options)["history"];
}

HistoryOptions all_steps(HistoryFormat format, int digits = 17, double interval_s = 0) {
  HistoryOptions o;
  o.detail = HistoryDetail::all;
  o.format = format;
  o.digits = digits;
  o.interval_s = interval_s;
  return o;
}

TEST(HistoryWire, ColumnsAreTheRowsTransposedWithTheirUnits) {
  const json rows = history_of(all_steps(HistoryFormat::rows));
  const json columns = history_of(all_steps(HistoryFormat::columns));
  ASSERT_EQ(columns["columns"], rows["columns"]);
  ASSERT_EQ(columns["series"].size(), rows["columns"].size());
  ASSERT_EQ(columns["units"].size(), rows["columns"].size());
  EXPECT_EQ(columns["units"][3], "s");
  EXPECT_EQ(columns["units"][6], "kt");
  EXPECT_EQ(columns["units"][7], "ft/min");
  EXPECT_EQ(columns["segments"], rows["segments"]);
  const json& r = rows["rows"];
  ASSERT_GT(r.size(), 300u);
  for (size_t c = 0; c < columns["series"].size(); ++c) {
    ASSERT_EQ(columns["series"][c].size(), r.size());
    for (size_t i = 0; i < r.size(); ++i) ASSERT_EQ(columns["series"][c][i], r[i][c]) << c << " " << i;
  }
}

TEST(HistoryWire, FewerDigitsRoundEachValueAndKeepEveryStep) {
  const json full = history_of(all_steps(HistoryFormat::rows));
  const json six = history_of(all_steps(HistoryFormat::rows, 6));
  ASSERT_EQ(six["rows"].size(), full["rows"].size());
  for (size_t i = 0; i < full["rows"].size(); ++i)
    for (size_t c = 3; c < full["columns"].size(); ++c) {
      const json& a = full["rows"][i][c];
      const json& b = six["rows"][i][c];
      if (a.is_null()) {
        EXPECT_TRUE(b.is_null());
        continue;
      }
      const double x = a.get<double>(), y = b.get<double>();
      EXPECT_LE(std::abs(x - y), 5e-6 * std::abs(x) + 1e-300) << i << " " << c;
    }
}

TEST(HistoryWire, WhatEachFormCostsPerStep) {
  const auto bytes_per_step = [](const HistoryOptions& o) {
    const json h = history_of(o);
    const size_t steps = o.format == HistoryFormat::rows ? h["rows"].size() : h["series"][0].size();
    return static_cast<double>(dump_text(h).size()) / static_cast<double>(steps);
  };
  const double rows17 = bytes_per_step(all_steps(HistoryFormat::rows));
  const double columns17 = bytes_per_step(all_steps(HistoryFormat::columns));
  const double columns6 = bytes_per_step(all_steps(HistoryFormat::columns, 6));
  RecordProperty("bytes_per_step_rows_17_digits", std::to_string(rows17));
  RecordProperty("bytes_per_step_columns_17_digits", std::to_string(columns17));
  RecordProperty("bytes_per_step_columns_6_digits", std::to_string(columns6));
  EXPECT_LT(columns17, rows17);
  EXPECT_LT(columns6, 0.75 * rows17);
  // Thinning to one step per 2 s (the steps are 0.2 to 1 s).
  const json thin = history_of(all_steps(HistoryFormat::columns, 6, 2.0));
  const json all = history_of(all_steps(HistoryFormat::columns, 6));
  EXPECT_LT(thin["series"][0].size(), all["series"][0].size() / 2);
}

}  // namespace
