// SIGTERM while a request is being computed: the request finishes, then the
// server exits 0.
#include <gtest/gtest.h>

#include <future>
#include <nlohmann/json.hpp>

#include "server_process.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;

namespace {

TEST(Shutdown, SigtermLetsTheRequestInFlightFinish) {
  ServerProcess server({"--max-grid-cases", "100000"});
  // A grid that takes a good fraction of a second to solve.
  std::vector<double> weights;
  for (int i = 0; i < 400; ++i) weights.push_back(110000 + 100.0 * i);
  const json body = {{"aircraft_id", "milstol-1973-sample"},
                     {"weights_lb", weights},
                     {"runway_altitudes_ft", {0, 2000, 4000, 6000, 8000}},
                     {"takeoff_rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}},
                     {"landing_rules", json::object()}};
  auto pending = std::async(std::launch::async, [&] {
    auto c = server.client();
    return c.Post("/v1/performance/matrix", body.dump(), "application/json");
  });
  // Wait until the request is in flight, then ask the server to stop.
  for (int i = 0; i < 400; ++i) {
    auto probe = server.client().Get("/metrics");
    if (probe && probe->body.find("milstol_http_requests_in_flight 2") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  server.send_signal(SIGTERM);
  auto result = pending.get();
  ASSERT_TRUE(result) << "the request in flight was cut off";
  EXPECT_EQ(result->status, 200);
  EXPECT_EQ(json::parse(result->body)["cases"].size(), 2000u);
  EXPECT_EQ(server.stop(SIGTERM), 0);
  EXPECT_NE(server.log().find("\"event\":\"stopping\""), std::string::npos);
  EXPECT_NE(server.log().find("\"event\":\"stopped\""), std::string::npos);
  // The stop was asked for before the matrix request was answered.
  const std::string log = server.log();
  const auto stopping = log.find("\"event\":\"stopping\"");
  const auto answered = log.find("\"path\":\"/v1/performance/matrix\"");
  ASSERT_NE(answered, std::string::npos);
  EXPECT_LT(stopping, answered);
}

}  // namespace
