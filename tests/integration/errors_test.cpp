// Every class of bad request: its status and a problem+json body that names
// the field and the rule.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "shared_server.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;
using milstol::testing_support::stop_shared_server;

namespace {

class Errors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--max-body-bytes", "200000", "--max-grid-cases", "50"});
  }
  static void TearDownTestSuite() { stop_shared_server(server_); }
  static json valid_takeoff() {
    return {{"aircraft", milstol::api::to_json(milstol::reference::sample_aircraft())},
            {"conditions", {{"weight_lb", 135000}, {"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}}},
            {"rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}}};
  }
  // Posts `body` and checks the status, the media type and the pointer.
  static json expect_problem(const std::string& path, const std::string& body, int status,
                             const std::string& pointer, const std::string& content_type = "application/json") {
    auto r = server_->client().Post(path.c_str(), body, content_type.c_str());
    EXPECT_TRUE(r) << path;
    if (!r) return {};
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json p = json::parse(r->body);
    EXPECT_EQ(p["status"], status);
    EXPECT_TRUE(p.contains("type") && p.contains("title") && p.contains("detail")) << p;
    if (!pointer.empty()) {
      EXPECT_EQ(p.value("pointer", ""), pointer) << p;
      EXPECT_EQ(p["detail"].get<std::string>().rfind(pointer + ": ", 0), 0u) << p;
    }
    return p;
  }
  static inline ServerProcess* server_ = nullptr;
};

TEST_F(Errors, MalformedJson) {
  const json p = expect_problem("/v1/takeoff", R"({"conditions": {"weight_lb": 1,})", 400, "");
  EXPECT_NE(p["detail"].get<std::string>().find("byte"), std::string::npos);
  expect_problem("/v1/takeoff", "", 400, "");
}

TEST_F(Errors, WrongType) {
  json b = valid_takeoff();
  b["conditions"]["weight_lb"] = "heavy";
  const json p = expect_problem("/v1/takeoff", b.dump(), 422, "/conditions/weight_lb");
  EXPECT_EQ(p["detail"], "/conditions/weight_lb: must be a number");
}

TEST_F(Errors, MissingField) {
  json b = valid_takeoff();
  b["conditions"].erase("weight_lb");
  EXPECT_EQ(expect_problem("/v1/takeoff", b.dump(), 422, "/conditions/weight_lb")["detail"],
            "/conditions/weight_lb: is required");
  b = valid_takeoff();
  b["rules"].erase("vmcg_kt");
  expect_problem("/v1/takeoff", b.dump(), 422, "/rules/vmcg_kt");
}

TEST_F(Errors, OutOfRangeNumbers) {
  json b = valid_takeoff();
  b["conditions"]["weight_lb"] = -5;
  EXPECT_EQ(expect_problem("/v1/takeoff", b.dump(), 422, "/conditions/weight_lb")["detail"],
            "/conditions/weight_lb: must be > 0 and at most 5000000");
  b = valid_takeoff();
  b["conditions"]["runway_altitude_ft"] = 250000;
  expect_problem("/v1/takeoff", b.dump(), 422, "/conditions/runway_altitude_ft");
  b = valid_takeoff();
  b["aircraft"]["wing_area_ft2"] = 0;
  expect_problem("/v1/takeoff", b.dump(), 422, "/aircraft/wing_area_ft2");
}

TEST_F(Errors, NanAndInfinityAreRefused) {
  // JSON has no NaN; a literal is malformed, an overflowing number too.
  std::string body = valid_takeoff().dump();
  const std::string weight = "\"weight_lb\":135000";
  const auto at = body.find(weight);
  ASSERT_NE(at, std::string::npos);
  expect_problem("/v1/takeoff", std::string(body).replace(at, weight.size(), "\"weight_lb\":NaN"), 400, "");
  // A number beyond a double's range is well-formed JSON that no field takes.
  const json p = expect_problem("/v1/takeoff", std::string(body).replace(at, weight.size(), "\"weight_lb\":1e999"),
                                422, "/conditions/weight_lb");
  EXPECT_EQ(p["type"], "urn:milstol:problem:invalid-field");
  expect_problem("/v1/takeoff", std::string(body).replace(at, weight.size(), "\"weight_lb\":-1e309"), 422,
                 "/conditions/weight_lb");
}

TEST_F(Errors, InconsistentTableSizes) {
  json b = valid_takeoff();
  b["aircraft"]["aero_tables"]["lift_coefficient"].erase(0);
  EXPECT_EQ(expect_problem("/v1/takeoff", b.dump(), 422, "/aircraft/aero_tables/lift_coefficient")["detail"],
            "/aircraft/aero_tables/lift_coefficient: must have 160 values, has 159");
  b = valid_takeoff();
  b["aircraft"]["propulsion"]["ram_drag_lb"].erase(0);
  expect_problem("/v1/takeoff", b.dump(), 422, "/aircraft/propulsion/ram_drag_lb");
}

TEST_F(Errors, NonIncreasingBreakpoints) {
  json b = valid_takeoff();
  b["aircraft"]["aero_tables"]["alpha_deg"][4] = 4;
  EXPECT_EQ(expect_problem("/v1/takeoff", b.dump(), 422, "/aircraft/aero_tables/alpha_deg/4")["detail"],
            "/aircraft/aero_tables/alpha_deg/4: breakpoints must be strictly increasing");
}

TEST_F(Errors, UnknownEnumerationAndField) {
  json b = valid_takeoff();
  b["conditions"]["atmosphere"]["day"] = "balmy";
  const json p = expect_problem("/v1/takeoff", b.dump(), 422, "/conditions/atmosphere/day");
  EXPECT_NE(p["detail"].get<std::string>().find("standard, tropic, polar, hot, cold, temperature"), std::string::npos);
  b = valid_takeoff();
  b["aircraft"]["configuration"] = "jet";
  expect_problem("/v1/takeoff", b.dump(), 422, "/aircraft/configuration");
  b = valid_takeoff();
  b["rules"]["vmcg_knots"] = 65;
  expect_problem("/v1/takeoff", b.dump(), 422, "/rules/vmcg_knots");
}

TEST_F(Errors, UnknownAircraftId) {
  json b = valid_takeoff();
  b.erase("aircraft");
  b["aircraft_id"] = "0123456789abcdef0123456789abcdef";
  const json p = expect_problem("/v1/takeoff", b.dump(), 404, "/aircraft_id");
  EXPECT_NE(p["detail"].get<std::string>().find("POST its definition to /v1/aircraft again"), std::string::npos);
  auto get = server_->client().Get("/v1/aircraft/0123456789abcdef0123456789abcdef");
  EXPECT_EQ(get->status, 404);
}

TEST_F(Errors, OversizedBodyWithLengthAndChunked) {
  const std::string big(300000, ' ');
  expect_problem("/v1/takeoff", "{" + big + "}", 413, "");
  // Chunked: no Content-Length. The server keeps the body only up to its
  // limit but drains the rest, so a client still writing reads the 413 rather
  // than a reset.
  for (int attempt = 0; attempt < 3; ++attempt) {
    auto c = server_->client();
    size_t sent = 0;
    auto r = c.Post(
        "/v1/takeoff",
        [&](size_t, httplib::DataSink& sink) {
          if (sent == 0) sink.write("{", 1);
          // A pause past the limit gives a server that stopped reading time
          // to close, which makes the race a certainty.
          if (sent == 250000) std::this_thread::sleep_for(std::chrono::milliseconds(30));
          if (sent < 400000) {
            sink.write(big.data(), 10000);
            sent += 10000;
          } else {
            sink.write("}", 1);
            sink.done();
          }
          return true;
        },
        "application/json");
    ASSERT_TRUE(r) << "attempt " << attempt << ": " << httplib::to_string(r.error());
    EXPECT_EQ(r->status, 413);
  }
}

TEST_F(Errors, GridTooLarge) {
  json b = {{"aircraft_id", "milstol-1973-sample"},
            {"weights_lb", std::vector<double>(51, 130000)},
            {"takeoff_rules", {{"vmcg_kt", 65}}}};
  const json p = expect_problem("/v1/performance/matrix", b.dump(), 422, "/weights_lb");
  EXPECT_NE(p["detail"].get<std::string>().find("51 cases; at most 50"), std::string::npos);
}

TEST_F(Errors, WrongContentType) {
  expect_problem("/v1/takeoff", valid_takeoff().dump(), 415, "", "text/xml");
  expect_problem("/v1/decks", "{}", 415, "", "application/json");
}

TEST_F(Errors, DeckSyntaxNamesTheLine) {
  const json p = expect_problem("/v1/decks", "$MAIN NWT=1, WTL=135000., BOGUS=3 $\n", 422, "", "text/plain");
  EXPECT_EQ(p["line"], 1);
}

TEST_F(Errors, UnknownRouteAndMethod) {
  auto c = server_->client();
  auto missing = c.Get("/v2/takeoff");
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(missing->get_header_value("Content-Type"), "application/problem+json");
  auto wrong = c.Delete("/v1/aircraft");
  EXPECT_EQ(wrong->status, 405);
  EXPECT_EQ(wrong->get_header_value("Allow"), "GET, HEAD, POST");
  auto get_takeoff = c.Get("/v1/takeoff");
  EXPECT_EQ(get_takeoff->status, 405);
  EXPECT_EQ(get_takeoff->get_header_value("Allow"), "POST");
}

TEST_F(Errors, NonConvergenceIsNotAnHttpError) {
  json b = valid_takeoff();
  b["conditions"]["weight_lb"] = 400000;
  auto r = server_->client().Post("/v1/takeoff", b.dump(), "application/json");
  ASSERT_EQ(r->status, 200) << r->body;
  const json result = json::parse(r->body)["result"];
  EXPECT_NE(result["status"], "balanced");
  EXPECT_FALSE(result["balanced"].get<bool>());
  EXPECT_EQ(result["warnings"].back()["severity"], "error");
}

}  // namespace
