// The bad-input catalogue (tests/data/bad-inputs.json) against the real
// server: one request per validation rule, its status, and the field named.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "server_process.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;

namespace {

json load_catalogue() {
  std::ifstream in(std::string(MILSTOL_TEST_DATA_DIR) + "/bad-inputs.json");
  return json::parse(in);
}

json valid_request(const std::string& endpoint) {
  json r = {{"aircraft", milstol::api::to_json(milstol::reference::sample_aircraft())},
            {"conditions", {{"weight_lb", 135000}, {"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}}}};
  r["rules"] = endpoint == "takeoff" ? json{{"vmcg_kt", 65}, {"vmca_kt", 85}} : json{{"flap_deg", 50}};
  return r;
}

// "RANGE:n" stands for the array 0, 1, ..., n-1 (too long to write out).
json expand(const json& value) {
  if (value.is_string() && value.get<std::string>().rfind("RANGE:", 0) == 0) {
    json out = json::array();
    for (int i = 0; i < std::stoi(value.get<std::string>().substr(6)); ++i) out.push_back(i);
    return out;
  }
  return value;
}

void remove_at(json& body, const std::string& pointer) {
  const json::json_pointer p(pointer);
  body[p.parent_pointer()].erase(p.back());
}

TEST(BadInputCatalogue, EveryRuleIsRefusedNamingItsField) {
  const json catalogue = load_catalogue();
  ASSERT_GE(catalogue["cases"].size(), 40u);
  ServerProcess server;
  auto client = server.client();
  for (const json& c : catalogue["cases"]) {
    const std::string endpoint = c["endpoint"];
    SCOPED_TRACE(c["rule"].get<std::string>());
    json body = c.contains("replace") ? c["replace"] : valid_request(endpoint);
    const json sets = c.value("set", json::object());
    const json removes = c.value("remove", json::array());
    for (const auto& [pointer, value] : sets.items()) body[json::json_pointer(pointer)] = expand(value);
    for (const auto& pointer : removes) remove_at(body, pointer.get<std::string>());
    auto r = client.Post(("/v1/" + endpoint).c_str(), body.dump(), "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, c["status"].get<int>()) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json problem = json::parse(r->body);
    EXPECT_EQ(problem.value("pointer", ""), c["pointer"].get<std::string>()) << r->body;
  }
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace
