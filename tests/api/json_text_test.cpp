// JsonText: JSON written straight from values, the bytes dump_text() writes
// of the same document; and the results written with it, in the canonical
// form (every object's keys in order) for the runs a request can ask for.
#include "milstol/api/json_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "milstol/api/text.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "result_text.hpp"
#include "told_sample.hpp"

using milstol::api::dump_text;
using milstol::api::JsonText;
using nlohmann::json;

namespace {

TEST(JsonText, NumbersAsNlohmannWritesThem) {
  for (double v : {0.0, -0.0, 1.0, 2500.0, 135000.0, 91.80000000000001, 1e-5, 1.5e-300, -2.5e21, 1e15, 1e16,
                   82.49332030621737, 0.1, 1.0 / 3.0}) {
    EXPECT_EQ(JsonText().value(v).finish(), dump_text(json(v))) << v;
  }
  EXPECT_EQ(JsonText().value(std::numeric_limits<double>::quiet_NaN()).finish(), "null");
  EXPECT_EQ(JsonText().value(std::numeric_limits<double>::infinity()).finish(), "null");
  EXPECT_EQ(JsonText().value(-17).finish(), "-17");
  EXPECT_EQ(JsonText().value(true).finish(), "true");
}

TEST(JsonText, StringsEscapedAsNlohmannEscapesThem) {
  for (const char* s : {"", "plain ASCII text", "quote \" and backslash \\", "tab\tnew line\n\x01", "\x7F",
                        "\xC3\xA9t\xC3\xA9", "bad \xFF byte"}) {
    EXPECT_EQ(JsonText().value(s).finish(), dump_text(json(s))) << s;
  }
}

TEST(JsonText, ObjectsAndArraysAsTheDocumentIsWritten) {
  JsonText out;
  out.begin_object()
      .member("a", 1.5)
      .key("b")
      .begin_array()
      .value(1)
      .begin_object()
      .end_object()
      .begin_array()
      .end_array()
      .value("x")
      .end_array()
      .key("c")
      .raw("{\"z\":null}")
      .member("d", false)
      .end_object();
  const json expected{{"a", 1.5}, {"b", {1, json::object(), json::array(), "x"}}, {"c", {{"z", nullptr}}}, {"d", false}};
  EXPECT_EQ(out.finish(), dump_text(expected));
}

TEST(JsonText, KeysOutOfOrderAndMisplacedValuesAreRefused) {
  EXPECT_THROW(JsonText().begin_object().member("b", 1).member("a", 2), std::logic_error);
  EXPECT_THROW(JsonText().begin_object().member("a", 1).member("a", 2), std::logic_error);
  EXPECT_THROW(JsonText().begin_object().value(1), std::logic_error);
  EXPECT_THROW(JsonText().begin_array().key("a"), std::logic_error);
  EXPECT_THROW(JsonText().begin_object().finish(), std::logic_error);
  EXPECT_THROW(JsonText().value(1).value(2), std::logic_error);
  // Keys sort as nlohmann's std::map sorts them: byte by byte.
  EXPECT_NO_THROW(JsonText().begin_object().member("balance_iterations", 1).member("balanced", true).end_object());
}

// A result text is canonical when parsing and writing it gives it back.
void expect_canonical(const std::string& text) { EXPECT_EQ(dump_text(json::parse(text)), text); }

TEST(ResultText, TakeoffsAndLandingsAreWrittenInTheCanonicalForm) {
  using namespace milstol;
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const Conditions sample = reference::sample_conditions();
  const TakeoffRules takeoff_rules = reference::sample_takeoff_rules();
  const LandingRules landing_rules = reference::sample_landing_rules();
  const api::HistoryOptions none, all{api::HistoryDetail::all, 0.0}, columns{api::HistoryDetail::all, 1.0,
                                                                              api::HistoryFormat::columns, 6};
  SolveOptions history;
  history.record_history = true;

  const TakeoffResult takeoff = solve_takeoff(*aircraft, sample, takeoff_rules, history);
  const std::string text = api::result_text(takeoff, none);
  expect_canonical(text);
  const json j = json::parse(text);
  EXPECT_EQ(j.at("v1_kt").get<double>(), takeoff.v1_kt);
  EXPECT_EQ(j.at("warnings").size(), takeoff.warnings.size());
  EXPECT_FALSE(j.contains("history"));
  expect_canonical(api::result_text(takeoff, all));
  expect_canonical(api::result_text(takeoff, columns));
  expect_canonical(api::result_text(solve_landing(*aircraft, sample, landing_rules, history), all));

  // On a runway under far-25: the runway report, the paths and the far-25
  // figures each at their place.
  TakeoffRules far25 = takeoff_rules;
  far25.standard = RuleSet::far_25;
  const TakeoffResult on_runway = solve_takeoff(*aircraft, fixtures::sample_on_runway(6000), far25);
  ASSERT_TRUE(on_runway.runway && on_runway.far25);
  const json r = json::parse(api::result_text(on_runway, none));
  EXPECT_TRUE(r.contains("runway") && r.contains("far25") && r.contains("engine_out_path"));
  expect_canonical(api::result_text(on_runway, none));
  LandingRules far25_landing = landing_rules;
  far25_landing.standard = RuleSet::far_25;
  const LandingResult landing = solve_landing(*aircraft, fixtures::sample_on_runway(6000), far25_landing);
  ASSERT_TRUE(landing.runway && landing.far25);
  expect_canonical(api::result_text(landing, none));

  // A result with values the solver has no finite figure for: null.
  TakeoffResult empty;
  empty.v1_kt = std::nan("");
  EXPECT_TRUE(json::parse(api::result_text(empty, none)).at("v1_kt").is_null());
  expect_canonical(api::result_text(empty, none));
}

}  // namespace
