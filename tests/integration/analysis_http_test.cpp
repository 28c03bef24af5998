// The planner analyses over HTTP against the real server, checked against
// the server's own single runs: the weight found fed back to /v1/takeoff and
// /v1/landing, the sensitivities against differences of matrix cases, the
// charts against /v1/takeoff and /v1/landing, and the accuracy option.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "milstol/atmosphere.hpp"
#include "shared_server.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;
using milstol::testing_support::stop_shared_server;

namespace {

const json site = {{"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}};
const json takeoff_rules = {{"vmcg_kt", 65}, {"vmca_kt", 85}};
const json landing_rules = {{"flap_deg", 50}, {"max_sink_rate_fps", 12}};

class Analyses : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess(); }
  static void TearDownTestSuite() { stop_shared_server(server_); }
  static json post(const std::string& path, const json& body, int status = 200) {
    auto r = server_->client().Post(path.c_str(), body.dump(), "application/json");
    EXPECT_TRUE(r) << path;
    if (!r) return {};
    EXPECT_EQ(r->status, status) << path << ": " << r->body;
    return json::parse(r->body);
  }
  static json conditions(double weight_lb) {
    json c = site;
    c["weight_lb"] = weight_lb;
    return c;
  }
  static inline ServerProcess* server_ = nullptr;
};

// Numbers equal to 1e-9 relative.
void expect_close(double actual, double expected, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::max(1.0, std::abs(expected))) << what;
}

TEST_F(Analyses, TheTakeoffWeightFoundBalancesOnTheRunwayWithinAFoot) {
  int checked = 0;
  for (double runway_ft : {2300.0, 2400.0, 2500.0, 2600.0, 2700.0, 2800.0}) {
    SCOPED_TRACE(runway_ft);
    const json limit = post("/v1/takeoff/weight-limit", {{"aircraft_id", "milstol-1973-sample"},
                                                         {"conditions", site},
                                                         {"rules", takeoff_rules},
                                                         {"runway_length_available_ft", runway_ft},
                                                         {"min_weight_lb", 100000},
                                                         {"max_weight_lb", 200000}});
    const json& w = limit["weight_limit"];
    ASSERT_EQ(w["status"], "found") << w;
    EXPECT_EQ(w["binding_constraint"], "field_length");
    const double weight_lb = w["weight_lb"];
    const json run = post("/v1/takeoff", {{"aircraft_id", "milstol-1973-sample"},
                                          {"conditions", conditions(weight_lb)},
                                          {"rules", takeoff_rules}});
    const double bfl = run["result"]["balanced_field_length_ft"];
    // The same run as the search's, to the bit, and within the runway.
    EXPECT_EQ(bfl, w["balanced_field_length_ft"].get<double>());
    EXPECT_EQ(run["result"], limit["result"]);
    EXPECT_LE(bfl, runway_ft);
    EXPECT_GT(w["next_balanced_field_length_ft"].get<double>(), runway_ft);
    if (w["distance_jumps"].get<bool>()) continue;  // no weight gives a field within a foot
    EXPECT_NEAR(bfl, runway_ft, 1.0) << "weight " << weight_lb;
    ++checked;
  }
  EXPECT_GE(checked, 2) << "too few runway lengths without a jump to check";
}

TEST_F(Analyses, TheLandingWeightFoundStopsInTheDistanceWithinAFoot) {
  int checked = 0;
  for (double distance_ft : {1250.0, 1300.0, 1350.0, 1400.0, 1450.0}) {
    SCOPED_TRACE(distance_ft);
    const json limit = post("/v1/landing/weight-limit", {{"aircraft_id", "milstol-1973-sample"},
                                                         {"conditions", site},
                                                         {"rules", landing_rules},
                                                         {"landing_distance_available_ft", distance_ft},
                                                         {"min_weight_lb", 100000},
                                                         {"max_weight_lb", 200000}});
    const json& w = limit["weight_limit"];
    ASSERT_EQ(w["status"], "found") << w;
    const json run = post("/v1/landing", {{"aircraft_id", "milstol-1973-sample"},
                                          {"conditions", conditions(w["weight_lb"])},
                                          {"rules", landing_rules}});
    const double total = run["result"]["total_distance_ft"];
    EXPECT_EQ(total, w["total_distance_ft"].get<double>());
    EXPECT_LE(total, distance_ft);
    if (w["distance_jumps"].get<bool>()) continue;
    EXPECT_NEAR(total, distance_ft, 1.0);
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST_F(Analyses, AClimbRateMinimumBindsTheTakeoff) {
  // The one-engine-out climb rate at liftoff falls with the weight: a minimum
  // above what the field-limited weight climbs binds a lighter weight.
  const json field = post("/v1/takeoff/weight-limit", {{"aircraft_id", "milstol-1973-sample"},
                                                       {"conditions", site},
                                                       {"rules", takeoff_rules},
                                                       {"runway_length_available_ft", 2500},
                                                       {"min_weight_lb", 100000},
                                                       {"max_weight_lb", 200000}});
  const double climb_at_limit = field["result"]["liftoff"]["climb_rate_available_fpm"];
  const json climb = post("/v1/takeoff/weight-limit", {{"aircraft_id", "milstol-1973-sample"},
                                                       {"conditions", site},
                                                       {"rules", takeoff_rules},
                                                       {"runway_length_available_ft", 2500},
                                                       {"min_weight_lb", 100000},
                                                       {"max_weight_lb", 200000},
                                                       {"min_climb_rate_fpm", climb_at_limit + 100}});
  const json& w = climb["weight_limit"];
  ASSERT_EQ(w["status"], "found") << w;
  EXPECT_EQ(w["binding_constraint"], "climb_rate");
  EXPECT_LT(w["weight_lb"].get<double>(), field["weight_limit"]["weight_lb"].get<double>());
  EXPECT_GE(climb["result"]["liftoff"]["climb_rate_available_fpm"].get<double>(), climb_at_limit + 100);
  EXPECT_GT(w["margin_ft"].get<double>(), 1.0);  // the field is not what limits it
}

// The difference the report says it took, from matrix cases at x0 + k h.
double difference(const json& s, const std::function<double(double)>& f, double x0, double per_unit) {
  const std::string scheme = s["scheme"];
  double h = 0;
  for (const char* key : {"step_lb", "step_ft", "step_deg_F", "step_kt"})
    if (s.contains(key)) h = s[key];
  if (scheme == "central") return (f(x0 + h) - f(x0 - h)) / (2 * h) * per_unit;
  if (scheme == "backward") return (f(x0) - f(x0 - h)) / h * per_unit;
  if (s["spans_jump"].get<bool>() && s["jump_ft"].get<double>() != 0.0)
    return (f(x0 + h) - f(x0)) / h * per_unit;  // first order, past a jump below x0
  return (-3 * f(x0) + 4 * f(x0 + h) - f(x0 + 2 * h)) / (2 * h) * per_unit;
}

TEST_F(Analyses, TakeoffSensitivitiesAreTheDifferencesOfMatrixCases) {
  const double w0 = 125000, h0 = 2500;
  const json report = post("/v1/takeoff/sensitivities", {{"aircraft_id", "milstol-1973-sample"},
                                                         {"conditions", conditions(w0)},
                                                         {"rules", takeoff_rules}});
  ASSERT_TRUE(report["base"]["valid"].get<bool>()) << report;
  const json& s = report["sensitivities"];
  const auto bfl = [&](const json& axes) {
    json request = {{"aircraft_id", "milstol-1973-sample"}, {"takeoff_rules", takeoff_rules}};
    request.update(axes);
    return post("/v1/performance/matrix", request)["cases"][0]["takeoff"]["balanced_field_length_ft"].get<double>();
  };
  const json hot = {{{"day", "hot"}}};
  for (const char* v : {"weight", "runway_altitude", "temperature", "headwind"}) ASSERT_TRUE(s[v]["valid"]) << s[v];
  EXPECT_EQ(s["weight"]["scheme"], "central");
  expect_close(s["weight"]["ft_per_1000_lb"],
               difference(s["weight"], [&](double w) {
                 return bfl({{"weights_lb", {w}}, {"runway_altitudes_ft", {h0}}, {"atmospheres", hot}});
               }, w0, 1000), "weight");
  expect_close(s["runway_altitude"]["ft_per_1000_ft"],
               difference(s["runway_altitude"], [&](double h) {
                 return bfl({{"weights_lb", {w0}}, {"runway_altitudes_ft", {h}}, {"atmospheres", hot}});
               }, h0, 1000), "runway altitude");
  // The temperature is differenced about the hot day's temperature at the runway, held by a user temperature.
  const double t0 = milstol::atmosphere(h0, {milstol::DayType::hot, 0}).temperature_F;
  expect_close(s["temperature"]["ft_per_deg_F"],
               difference(s["temperature"], [&](double t) {
                 return bfl({{"weights_lb", {w0}},
                             {"runway_altitudes_ft", {h0}},
                             {"atmospheres", {{{"day", "temperature"}, {"temperature_F", t}}}}});
               }, t0, 1), "temperature");
  EXPECT_EQ(s["headwind"]["scheme"], "forward");  // from a zero headwind, one-sided
  expect_close(s["headwind"]["ft_per_kt"],
               difference(s["headwind"], [&](double v) {
                 return bfl({{"weights_lb", {w0}}, {"runway_altitudes_ft", {h0}}, {"headwinds_kt", {v}},
                             {"atmospheres", hot}});
               }, 0, 1), "headwind");
  EXPECT_GT(s["weight"]["ft_per_1000_lb"].get<double>(), 0);
}

TEST_F(Analyses, LandingSensitivitiesAreTheDifferencesOfMatrixCases) {
  const double w0 = 135000;
  const json report = post("/v1/landing/sensitivities", {{"aircraft_id", "milstol-1973-sample"},
                                                         {"conditions", conditions(w0)},
                                                         {"rules", landing_rules},
                                                         {"steps", {{"weight_lb", 2000}}}});
  const json& s = report["sensitivities"]["weight"];
  ASSERT_TRUE(s["valid"].get<bool>()) << s;
  EXPECT_EQ(s["step_lb"], 2000.0);
  const json m = post("/v1/performance/matrix", {{"aircraft_id", "milstol-1973-sample"},
                                                 {"weights_lb", {w0 - 2000, w0, w0 + 2000}},
                                                 {"runway_altitudes_ft", {2500}},
                                                 {"atmospheres", {{{"day", "hot"}}}},
                                                 {"landing_rules", landing_rules}});
  const auto f = [&](double w) {
    return m["cases"][static_cast<size_t>(std::lround((w - w0) / 2000 + 1))]["landing"]["total_distance_ft"]
        .get<double>();
  };
  expect_close(s["ft_per_1000_lb"], difference(s, f, w0, 1000), "landing weight");
  expect_close(report["base"]["total_distance_ft"], f(w0), "base");
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') cell += '"', ++i;
      else if (c == '"') quoted = false;
      else cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell), cell.clear();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      row.push_back(cell), cell.clear();
      rows.push_back(row), row.clear();
      ++i;
    } else {
      cell += c;
    }
  }
  EXPECT_TRUE(row.empty() && cell.empty()) << "the last row does not end with CRLF";
  return rows;
}

TEST_F(Analyses, ChartsAreTheSingleRunsPointByPointAndTheCsvSaysTheSame) {
  const json request = {{"aircraft_id", "milstol-1973-sample"},
                        {"weights_lb", {115000, 125000, 135000}},
                        {"runway_altitudes_ft", {0, 2500}},
                        {"atmospheres", {{{"day", "standard"}}, {{"day", "temperature"}, {"temperature_F", 95}}}},
                        {"headwind_kt", 5},
                        {"takeoff_rules", takeoff_rules},
                        {"landing_rules", landing_rules},
                        {"runway_length_available_ft", 2500},
                        {"min_weight_lb", 100000},
                        {"max_weight_lb", 200000}};
  const json charts = post("/v1/charts", request);
  ASSERT_EQ(charts["curves"].size(), 4u);
  for (const json& curve : charts["curves"]) {
    ASSERT_EQ(curve["points"].size(), 3u);
    EXPECT_FALSE(curve.contains("landing_weight_limit"));
    for (const json& p : curve["points"]) {
      const json c = {{"weight_lb", p["weight_lb"]},
                      {"runway_altitude_ft", curve["runway_altitude_ft"]},
                      {"headwind_kt", 5},
                      {"atmosphere", curve["atmosphere"]}};
      SCOPED_TRACE(c.dump());
      const json t = post("/v1/takeoff", {{"aircraft_id", "milstol-1973-sample"}, {"conditions", c},
                                          {"rules", takeoff_rules}})["result"];
      for (const auto& [key, value] : p["takeoff"].items()) EXPECT_EQ(value, t[key]) << key;
      const json l = post("/v1/landing", {{"aircraft_id", "milstol-1973-sample"}, {"conditions", c},
                                          {"rules", landing_rules}})["result"];
      for (const auto& [key, value] : p["landing"].items()) EXPECT_EQ(value, l[key]) << key;
    }
    // The curve's weight limit is the weight-limit route's.
    json limit_request = {{"aircraft_id", "milstol-1973-sample"},
                          {"conditions", {{"runway_altitude_ft", curve["runway_altitude_ft"]},
                                          {"headwind_kt", 5},
                                          {"atmosphere", curve["atmosphere"]}}},
                          {"rules", takeoff_rules},
                          {"runway_length_available_ft", 2500},
                          {"min_weight_lb", 100000},
                          {"max_weight_lb", 200000}};
    EXPECT_EQ(curve["takeoff_weight_limit"], post("/v1/takeoff/weight-limit", limit_request)["weight_limit"]);
  }

  auto csv = server_->client().Post("/v1/charts?format=csv", request.dump(), "application/json");
  ASSERT_TRUE(csv);
  ASSERT_EQ(csv->status, 200) << csv->body;
  EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv; charset=utf-8; header=present");
  EXPECT_EQ(csv->get_header_value("Content-Disposition"), "attachment; filename=\"milstol-chart.csv\"");
  const auto rows = parse_csv(csv->body);
  ASSERT_EQ(rows.size(), 1u + 4u * 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"runway_altitude_ft", "day", "temperature_F", "weight_lb",
                                               "takeoff_status", "balanced_field_length_ft", "v1_kt", "vr_kt",
                                               "vlof_kt", "landing_status", "total_landing_distance_ft",
                                               "approach_speed_kt"}));
  size_t row = 1;
  for (const json& curve : charts["curves"]) {
    for (const json& p : curve["points"]) {
      const auto& cells = rows[row++];
      ASSERT_EQ(cells.size(), 12u);
      EXPECT_EQ(std::stod(cells[0]), curve["runway_altitude_ft"].get<double>());
      EXPECT_EQ(cells[1], curve["atmosphere"]["day"]);
      EXPECT_EQ(cells[2], curve["atmosphere"].contains("temperature_F") ? "95.0" : "");
      EXPECT_EQ(std::stod(cells[3]), p["weight_lb"].get<double>());
      EXPECT_EQ(cells[4], p["takeoff"]["status"]);
      EXPECT_EQ(std::stod(cells[5]), p["takeoff"]["balanced_field_length_ft"].get<double>());  // every digit
      EXPECT_EQ(std::stod(cells[6]), p["takeoff"]["v1_kt"].get<double>());
      EXPECT_EQ(cells[9], p["landing"]["status"]);
      EXPECT_EQ(std::stod(cells[10]), p["landing"]["total_distance_ft"].get<double>());
      EXPECT_EQ(std::stod(cells[11]), p["landing"]["approach_speed_kt"].get<double>());
    }
  }

  httplib::Headers accept = {{"Accept", "text/csv"}};
  auto limits = server_->client().Post("/v1/charts?table=weight-limits", accept, request.dump(), "application/json");
  ASSERT_EQ(limits->status, 200) << limits->body;
  const auto limit_rows = parse_csv(limits->body);
  ASSERT_EQ(limit_rows.size(), 1u + 4u);
  EXPECT_EQ(limit_rows[0].size(), 9u);
  EXPECT_EQ(limit_rows[1][3], "found");
  EXPECT_EQ(std::stod(limit_rows[1][4]), charts["curves"][0]["takeoff_weight_limit"]["weight_lb"].get<double>());
  EXPECT_EQ(limit_rows[1][6], "");  // no landing limit asked

  // JSON when the client prefers it, or names no CSV.
  httplib::Headers prefers_json = {{"Accept", "application/json, text/csv;q=0.5"}};
  auto j = server_->client().Post("/v1/charts", prefers_json, request.dump(), "application/json");
  EXPECT_EQ(j->get_header_value("Content-Type"), "application/json");
  auto by_id = server_->client().Post("/v1/aircraft/milstol-1973-sample/charts?format=json", request.dump(),
                                      "application/json");
  ASSERT_EQ(by_id->status, 200) << by_id->body;
  EXPECT_EQ(json::parse(by_id->body), charts);
  EXPECT_EQ(by_id->get_header_value("X-Cache-Hits"), "4");
}

TEST_F(Analyses, ConvergedAccuracyDiffersFromFaithfulAndIsEchoed) {
  json request = {{"aircraft_id", "milstol-1973-sample"}, {"conditions", conditions(135000)}, {"rules", takeoff_rules}};
  const json faithful = post("/v1/takeoff", request);
  EXPECT_EQ(faithful["accuracy"], (json{{"mode", "faithful"}}));
  request["accuracy"] = {{"mode", "converged"}};
  const json converged = post("/v1/takeoff", request);
  EXPECT_EQ(converged["accuracy"], (json{{"mode", "converged"}, {"tolerance", 1e-8}}));
  EXPECT_EQ(converged["result"]["status"], "balanced");
  const double a = faithful["result"]["balanced_field_length_ft"], b = converged["result"]["balanced_field_length_ft"];
  EXPECT_NE(a, b);
  EXPECT_NEAR(a, b, 0.01 * a);  // the same physics, integrated more closely
  request["accuracy"] = {{"mode", "converged"}, {"tolerance", 1e-6}};
  EXPECT_EQ(post("/v1/takeoff", request)["accuracy"]["tolerance"], 1e-6);

  const json landing = post("/v1/landing", {{"aircraft_id", "milstol-1973-sample"},
                                            {"conditions", conditions(135000)},
                                            {"rules", landing_rules},
                                            {"accuracy", {{"mode", "converged"}}}});
  EXPECT_EQ(landing["accuracy"]["mode"], "converged");
  const json matrix = post("/v1/performance/matrix", {{"aircraft_id", "milstol-1973-sample"},
                                                      {"weights_lb", {135000}},
                                                      {"runway_altitudes_ft", {2500}},
                                                      {"atmospheres", {{{"day", "hot"}}}},
                                                      {"takeoff_rules", takeoff_rules},
                                                      {"accuracy", {{"mode", "converged"}}}});
  EXPECT_EQ(matrix["accuracy"]["mode"], "converged");
  EXPECT_EQ(matrix["cases"][0]["takeoff"], converged["result"]);  // the same run, whichever route
  const json limit = post("/v1/takeoff/weight-limit", {{"aircraft_id", "milstol-1973-sample"},
                                                       {"conditions", site},
                                                       {"rules", takeoff_rules},
                                                       {"runway_length_available_ft", 2500},
                                                       {"min_weight_lb", 100000},
                                                       {"max_weight_lb", 200000},
                                                       {"accuracy", {{"mode", "converged"}}}});
  EXPECT_EQ(limit["accuracy"]["mode"], "converged");
  EXPECT_EQ(limit["weight_limit"]["status"], "found");
  const json sensitivities = post("/v1/landing/sensitivities", {{"aircraft_id", "milstol-1973-sample"},
                                                                {"conditions", conditions(135000)},
                                                                {"rules", landing_rules},
                                                                {"accuracy", {{"mode", "converged"}}}});
  EXPECT_EQ(sensitivities["accuracy"]["mode"], "converged");
  EXPECT_EQ(sensitivities["base"]["total_distance_ft"], landing["result"]["total_distance_ft"]);
}

TEST_F(Analyses, ByIdRoutesAnswerAsTheirTwinsAndWrongMethodsAre405) {
  const json limit = {{"conditions", site}, {"rules", landing_rules}, {"landing_distance_available_ft", 1400},
                      {"min_weight_lb", 100000}, {"max_weight_lb", 200000}};
  json with_id = limit;
  with_id["aircraft_id"] = "milstol-1973-sample";
  EXPECT_EQ(post("/v1/aircraft/milstol-1973-sample/landing/weight-limit", limit), post("/v1/landing/weight-limit", with_id));
  const json s = {{"conditions", conditions(130000)}, {"rules", takeoff_rules}};
  with_id = s;
  with_id["aircraft_id"] = "milstol-1973-sample";
  EXPECT_EQ(post("/v1/aircraft/milstol-1973-sample/takeoff/sensitivities", s), post("/v1/takeoff/sensitivities", with_id));
  const json unknown = post("/v1/aircraft/0123456789abcdef0123456789abcdef/takeoff/weight-limit", limit, 404);
  EXPECT_EQ(unknown["type"], "urn:milstol:problem:unknown-aircraft");
  for (const char* path : {"/v1/takeoff/weight-limit", "/v1/landing/weight-limit", "/v1/takeoff/sensitivities",
                           "/v1/landing/sensitivities", "/v1/charts", "/v1/aircraft/x/charts",
                           "/v1/aircraft/x/takeoff/weight-limit", "/v1/aircraft/x/landing/sensitivities"}) {
    auto r = server_->client().Get(path);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 405) << path;
    EXPECT_EQ(r->get_header_value("Allow"), "POST") << path;
  }
  EXPECT_EQ(server_->client().Get("/v1/takeoff/weight-limits")->status, 404);
  auto query = server_->client().Post("/v1/charts?format=xml", "{}", "application/json");
  EXPECT_EQ(query->status, 400);
  EXPECT_EQ(json::parse(query->body)["type"], "urn:milstol:problem:invalid-query");
}

}  // namespace
