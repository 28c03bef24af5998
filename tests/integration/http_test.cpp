// The real server process answering real requests: the sample case, ids,
// caching, by-id routes, the matrix and the deck endpoint.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "shared_server.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;
using milstol::testing_support::stop_shared_server;

namespace {

json sample_conditions() {
  return {{"weight_lb", 135000}, {"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}};
}
json sample_takeoff_rules() { return milstol::api::to_json(milstol::reference::sample_takeoff_rules()); }
json sample_landing_rules() { return {{"flap_deg", 50}, {"max_sink_rate_fps", 12}}; }

class Http : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess(); }
  static void TearDownTestSuite() { stop_shared_server(server_); }

  static httplib::Result post(const std::string& path, const json& body) {
    return server_->client().Post(path.c_str(), body.dump(), "application/json");
  }
  static json body_of(const httplib::Result& r) { return json::parse(r->body); }
  static double metric(const std::string& name) {
    auto r = server_->client().Get("/metrics");
    std::smatch m;
    const std::regex line("\n" + name + " ([0-9.e+]+)");
    if (!std::regex_search(r->body, m, line)) return -1;
    return std::stod(m[1]);
  }
  static inline ServerProcess* server_ = nullptr;
};

TEST_F(Http, HealthReadinessAndOpenApi) {
  auto c = server_->client();
  auto health = c.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(json::parse(health->body)["status"], "ok");
  EXPECT_EQ(c.Get("/readyz")->status, 200);
  auto spec = c.Get("/openapi.yaml");
  EXPECT_EQ(spec->status, 200);
  EXPECT_NE(spec->body.find("openapi: 3.1"), std::string::npos);
  auto metrics = c.Get("/metrics");
  EXPECT_NE(metrics->body.find("# TYPE milstol_http_requests_total counter"), std::string::npos);
}

TEST_F(Http, SampleTakeoffGivesTheCoresFigures) {
  auto r = post("/v1/takeoff", {{"aircraft_id", "milstol-1973-sample"},
                                {"conditions", sample_conditions()},
                                {"rules", sample_takeoff_rules()}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json result = body_of(r)["result"];
  const auto aircraft = milstol::Aircraft::build(milstol::reference::sample_aircraft());
  const milstol::TakeoffResult core = milstol::solve_takeoff(*aircraft, milstol::reference::sample_conditions(),
                                                              milstol::reference::sample_takeoff_rules());
  EXPECT_EQ(result["status"], "balanced");
  EXPECT_EQ(result["v1_kt"].get<double>(), core.v1_kt);
  EXPECT_EQ(result["vr_kt"].get<double>(), core.vr_kt);
  EXPECT_EQ(result["balanced_field_length_ft"].get<double>(), core.balanced_field_length_ft);
  EXPECT_EQ(result["aborted_distance_ft"].get<double>(), core.aborted_distance_ft);
  EXPECT_NEAR(result["v1_kt"].get<double>(), 82.49, 0.05);
  EXPECT_EQ(result["balance_iterations"], 4);
  EXPECT_TRUE(r->has_header("X-Request-Id"));
}

TEST_F(Http, SampleLandingGivesTheCoresFigures) {
  auto r = post("/v1/landing", {{"aircraft_id", "milstol-1973-sample"},
                                {"conditions", sample_conditions()},
                                {"rules", sample_landing_rules()}});
  ASSERT_EQ(r->status, 200) << r->body;
  const json result = body_of(r)["result"];
  const auto aircraft = milstol::Aircraft::build(milstol::reference::sample_aircraft());
  const milstol::LandingResult core = milstol::solve_landing(*aircraft, milstol::reference::sample_conditions(),
                                                              milstol::reference::sample_landing_rules());
  EXPECT_EQ(result["total_distance_ft"].get<double>(), core.total_distance_ft);
  EXPECT_EQ(result["approach_speed_kt"].get<double>(), core.approach_speed_kt);
  EXPECT_NEAR(result["total_distance_ft"].get<double>(), 1293.6, 1.3);
  EXPECT_NEAR(result["glide_slope_deg"].get<double>(), -5.226, 0.001);
}

TEST_F(Http, InlineAndByIdAgree) {
  const json aircraft = milstol::api::to_json(milstol::reference::sample_aircraft());
  auto inline_r = post("/v1/takeoff", {{"aircraft", aircraft},
                                       {"conditions", sample_conditions()},
                                       {"rules", sample_takeoff_rules()}});
  ASSERT_EQ(inline_r->status, 200) << inline_r->body;
  const std::string id = body_of(inline_r)["aircraft_id"];
  auto by_id = post("/v1/takeoff", {{"aircraft_id", id}, {"conditions", sample_conditions()}, {"rules", sample_takeoff_rules()}});
  auto by_path = post("/v1/aircraft/" + id + "/takeoff", {{"conditions", sample_conditions()}, {"rules", sample_takeoff_rules()}});
  ASSERT_EQ(by_id->status, 200);
  ASSERT_EQ(by_path->status, 200) << by_path->body;
  EXPECT_EQ(body_of(inline_r)["result"], body_of(by_id)["result"]);
  EXPECT_EQ(body_of(inline_r)["result"], body_of(by_path)["result"]);
  auto builtin = post("/v1/takeoff", {{"aircraft_id", "milstol-1973-sample"},
                                      {"conditions", sample_conditions()},
                                      {"rules", sample_takeoff_rules()}});
  EXPECT_EQ(body_of(builtin)["result"]["v1_kt"], body_of(inline_r)["result"]["v1_kt"]);
}

TEST_F(Http, SameDefinitionReorderedGetsTheSameId) {
  json a = milstol::api::to_json(milstol::reference::sample_aircraft());
  a["name"] = "reordering test";
  auto first = post("/v1/aircraft", a);
  ASSERT_EQ(first->status, 201) << first->body;
  const std::string id = body_of(first)["id"];
  EXPECT_EQ(first->get_header_value("Location"), "/v1/aircraft/" + id);
  // Keys written in reverse order, with whitespace, integers for whole numbers.
  std::string reordered = "{\n";
  std::vector<std::string> keys;
  for (auto& item : a.items()) keys.push_back(item.key());
  for (auto k = keys.rbegin(); k != keys.rend(); ++k) {
    json value = a[*k];
    if (*k == "wing_area_ft2") value = 1550;  // 1550 instead of 1550.0
    reordered += "  \"" + *k + "\" :  " + value.dump(4) + (std::next(k) == keys.rend() ? "\n" : ",\n");
  }
  reordered += "}";
  auto second = server_->client().Post("/v1/aircraft", reordered, "application/json");
  ASSERT_EQ(second->status, 200) << second->body;
  EXPECT_EQ(body_of(second)["id"], id);
  EXPECT_FALSE(body_of(second)["created"].get<bool>());

  auto get = server_->client().Get(("/v1/aircraft/" + id).c_str());
  ASSERT_EQ(get->status, 200);
  EXPECT_EQ(get->get_header_value("ETag"), "\"" + id + "\"");
  EXPECT_EQ(json::parse(get->body)["name"], "reordering test");
  httplib::Headers if_none_match = {{"If-None-Match", "\"" + id + "\""}};
  auto not_modified = server_->client().Get(("/v1/aircraft/" + id).c_str(), if_none_match);
  EXPECT_EQ(not_modified->status, 304);
  EXPECT_TRUE(not_modified->body.empty());
}

TEST_F(Http, RepeatedTakeoffIsACacheHit) {
  const json request = {{"aircraft_id", "milstol-1973-sample"},
                        {"conditions", {{"weight_lb", 128765}, {"runway_altitude_ft", 1234}}},
                        {"rules", sample_takeoff_rules()}};
  const double hits_before = metric("milstol_result_cache_hits_total");
  auto first = post("/v1/takeoff", request);
  auto second = post("/v1/takeoff", request);
  ASSERT_EQ(first->status, 200);
  EXPECT_EQ(first->get_header_value("X-Cache"), "miss");
  EXPECT_EQ(second->get_header_value("X-Cache"), "hit");
  EXPECT_EQ(first->body, second->body);
  EXPECT_EQ(metric("milstol_result_cache_hits_total"), hits_before + 1);
}

TEST_F(Http, HistoryOnlyWhenAsked) {
  json request = {{"aircraft_id", "milstol-1973-sample"}, {"conditions", sample_conditions()}, {"rules", sample_takeoff_rules()}};
  EXPECT_FALSE(body_of(post("/v1/takeoff", request))["result"].contains("history"));
  request["options"] = {{"history", "all"}};
  const json all = body_of(post("/v1/takeoff", request))["result"]["history"];
  request["options"] = {{"history", "all"}, {"history_interval_s", 2.0}};
  const json thinned = body_of(post("/v1/takeoff", request))["result"]["history"];
  request["options"] = {{"history", "conditions"}};
  const json conditions = body_of(post("/v1/takeoff", request))["result"]["history"];
  EXPECT_GT(all["rows"].size(), thinned["rows"].size());
  EXPECT_GT(thinned["rows"].size(), conditions["rows"].size());
  EXPECT_EQ(all["columns"][0], "segment");
  EXPECT_EQ(all["segments"]["10"], "V=0 to V1 integration step");
}

TEST_F(Http, MatrixOfWeightsAndAltitudes) {
  auto r = post("/v1/performance/matrix", {{"aircraft_id", "milstol-1973-sample"},
                                           {"weights_lb", {125000, 135000}},
                                           {"runway_altitudes_ft", {0, 2500}},
                                           {"atmospheres", {{{"day", "hot"}}}},
                                           {"takeoff_rules", sample_takeoff_rules()},
                                           {"landing_rules", sample_landing_rules()}});
  ASSERT_EQ(r->status, 200) << r->body;
  const json m = body_of(r);
  ASSERT_EQ(m["count"], 4);
  ASSERT_EQ(m["cases"].size(), 4u);
  const json& sample = m["cases"][3];
  EXPECT_EQ(sample["weight_lb"], 135000.0);
  EXPECT_EQ(sample["runway_altitude_ft"], 2500.0);
  EXPECT_NEAR(sample["takeoff"]["v1_kt"].get<double>(), 82.49, 0.05);
  EXPECT_NEAR(sample["landing"]["total_distance_ft"].get<double>(), 1293.6, 1.3);
  EXPECT_LT(m["cases"][0]["takeoff"]["balanced_field_length_ft"].get<double>(),
            sample["takeoff"]["balanced_field_length_ft"].get<double>());
}

TEST_F(Http, OriginalDeckRunsUnchanged) {
  std::ifstream in(std::string(MILSTOL_TEST_DATA_DIR) + "/sample-deck.txt");
  const std::string deck(std::istreambuf_iterator<char>(in), {});
  auto r = server_->client().Post("/v1/decks", deck, "text/plain");
  ASSERT_EQ(r->status, 200) << r->body;
  const json d = body_of(r);
  ASSERT_EQ(d["runs"].size(), 2u);
  EXPECT_EQ(d["runs"][0]["kind"], "takeoff");
  EXPECT_NEAR(d["runs"][0]["cases"][0]["takeoff"]["v1_kt"].get<double>(), 82.49, 0.05);
  EXPECT_NEAR(d["runs"][0]["cases"][0]["takeoff"]["aborted_distance_ft"].get<double>(), 2405.43, 2.4);
  EXPECT_EQ(d["runs"][1]["kind"], "landing");
  EXPECT_NEAR(d["runs"][1]["cases"][0]["landing"]["total_distance_ft"].get<double>(), 1293.6, 1.3);
}

TEST_F(Http, ListsTheBuiltInAircraft) {
  auto r = server_->client().Get("/v1/aircraft");
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(json::parse(r->body)["builtin"][0]["id"], "milstol-1973-sample");
}

TEST_F(Http, LogsOneLinePerRequestWithItsId) {
  httplib::Headers headers = {{"X-Request-Id", "trace-me-42"}};
  auto r = server_->client().Get("/healthz", headers);
  EXPECT_EQ(r->get_header_value("X-Request-Id"), "trace-me-42");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::string log = server_->log();
  EXPECT_NE(log.find(R"("request_id":"trace-me-42")"), std::string::npos) << log.substr(0, 2000);
  EXPECT_NE(log.find(R"("method":"GET","path":"/healthz")"), std::string::npos);
}

}  // namespace
