// The bad-input catalogue (tests/data/bad-inputs.json) against the real
// server: one request per validation rule, its status, and the field named.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "server_process.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;

namespace {

json load_catalogue(const char* name) {
  std::ifstream in(std::string(MILSTOL_TEST_DATA_DIR) + "/" + name);
  return json::parse(in);
}

json valid_request(const std::string& endpoint) {
  json r = {{"aircraft", milstol::api::to_json(milstol::reference::sample_aircraft())},
            {"conditions", {{"weight_lb", 135000}, {"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}}}};
  r["rules"] = endpoint == "takeoff" ? json{{"vmcg_kt", 65}, {"vmca_kt", 85}} : json{{"flap_deg", 50}};
  return r;
}

// "RANGE:n" stands for the array 0, 1, ..., n-1 (too long to write out), or
// at /atmospheres for n standard days.
json expand(const json& value, const std::string& pointer) {
  if (value.is_string() && value.get<std::string>().rfind("RANGE:", 0) == 0) {
    json out = json::array();
    for (int i = 0; i < std::stoi(value.get<std::string>().substr(6)); ++i)
      out.push_back(pointer == "/atmospheres" ? json{{"day", "standard"}} : json(i));
    return out;
  }
  return value;
}

void remove_at(json& body, const std::string& pointer) {
  const json::json_pointer p(pointer);
  body[p.parent_pointer()].erase(p.back());
}

// Each case: its endpoint's valid request (or its "replace" body) with the
// case's fields set and removed, posted with its query; the status and the
// pointer the problem names must be the case's.
template <typename ValidRequest>
void refuse_each(const json& cases, ValidRequest valid_request) {
  ServerProcess server;
  auto client = server.client();
  std::set<std::string> endpoints;
  for (const json& c : cases) {
    const std::string endpoint = c["endpoint"];
    SCOPED_TRACE(c["rule"].get<std::string>());
    if (endpoints.insert(endpoint).second) {  // the request each case starts from is valid
      auto ok = client.Post(("/v1/" + endpoint).c_str(), valid_request(endpoint).dump(), "application/json");
      ASSERT_TRUE(ok);
      EXPECT_EQ(ok->status, 200) << endpoint << ": " << ok->body;
    }
    json body = c.contains("replace") ? c["replace"] : valid_request(endpoint);
    const json sets = c.value("set", json::object());
    const json removes = c.value("remove", json::array());
    for (const auto& [pointer, value] : sets.items()) body[json::json_pointer(pointer)] = expand(value, pointer);
    for (const auto& pointer : removes) remove_at(body, pointer.get<std::string>());
    auto r = client.Post(("/v1/" + endpoint + c.value("query", "")).c_str(), body.dump(), "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, c["status"].get<int>()) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json problem = json::parse(r->body);
    EXPECT_EQ(problem.value("pointer", ""), c["pointer"].get<std::string>()) << r->body;
  }
  EXPECT_EQ(server.stop(), 0);
}

TEST(BadInputCatalogue, EveryRuleIsRefusedNamingItsField) {
  const json catalogue = load_catalogue("bad-inputs.json");
  ASSERT_GE(catalogue["cases"].size(), 40u);
  refuse_each(catalogue["cases"], valid_request);
}

json analysis_request(const std::string& endpoint) {
  const json site = {{"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}};
  json conditions = site;
  conditions["weight_lb"] = 135000;
  const json takeoff_rules = {{"vmcg_kt", 65}, {"vmca_kt", 85}};
  const json landing_rules = {{"flap_deg", 50}, {"max_sink_rate_fps", 12}};
  const json id = {{"aircraft_id", "milstol-1973-sample"}};
  json r = id;
  if (endpoint == "takeoff" || endpoint == "takeoff/sensitivities")
    r.update({{"conditions", conditions}, {"rules", takeoff_rules}, {"accuracy", json::object()}});
  if (endpoint == "landing" || endpoint == "landing/sensitivities")
    r.update({{"conditions", conditions}, {"rules", landing_rules}, {"accuracy", json::object()}});
  if (endpoint.find("sensitivities") != std::string::npos) r["steps"] = json::object();
  if (endpoint == "takeoff/weight-limit")
    r.update({{"conditions", site}, {"rules", takeoff_rules}, {"runway_length_available_ft", 2500}});
  if (endpoint == "landing/weight-limit")
    r.update({{"conditions", site}, {"rules", landing_rules}, {"landing_distance_available_ft", 1400}});
  if (endpoint.find("weight-limit") != std::string::npos)
    r.update({{"min_weight_lb", 100000}, {"max_weight_lb", 160000}, {"accuracy", json::object()}});
  if (endpoint == "performance/matrix")
    r.update({{"weights_lb", {135000}}, {"takeoff_rules", takeoff_rules}, {"accuracy", json::object()}});
  const json tora = {{"distances", {{"takeoff_run_available_ft", 2500}}}};
  if (endpoint == "told") {
    json on_runway = conditions;
    on_runway["runway"] = tora;
    r.update({{"conditions", on_runway}, {"takeoff_rules", takeoff_rules}, {"landing_rules", landing_rules},
              {"accuracy", json::object()}});
  }
  if (endpoint == "told/weight-limit") {
    json on_runway = site;
    on_runway["runway"] = tora;
    r.update({{"conditions", on_runway}, {"takeoff_rules", takeoff_rules}, {"min_weight_lb", 100000},
              {"max_weight_lb", 160000}, {"accuracy", json::object()}});
  }
  if (endpoint == "charts")
    r.update({{"weights_lb", {120000, 135000}},
              {"runway_altitudes_ft", {2500}},
              {"atmospheres", {{{"day", "hot"}}}},
              {"takeoff_rules", takeoff_rules},
              {"landing_rules", landing_rules},
              {"runway_length_available_ft", 2500},
              {"landing_distance_available_ft", 1400},
              {"min_weight_lb", 100000},
              {"max_weight_lb", 160000},
              {"accuracy", json::object()}});
  return r;
}

TEST(BadInputCatalogue, EveryAnalysisAndAccuracyRuleIsRefusedNamingItsField) {
  const json catalogue = load_catalogue("bad-inputs-analyses.json");
  ASSERT_GE(catalogue["cases"].size(), 50u);
  refuse_each(catalogue["cases"], analysis_request);
}

}  // namespace
