// The limits that hold over HTTP: JSON nesting depth, requests in flight,
// the compute deadline per request. (Body size, grid size and table sizes
// are in errors_test.cpp and the bad-input catalogue.)
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <thread>
#include <nlohmann/json.hpp>

#include "server_process.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;

namespace {

const std::string sample_takeoff =
    R"({"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000,"runway_altitude_ft":2500,)"
    R"("atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}})";

TEST(Limits, JsonNestingDepth) {
  ServerProcess server;
  const std::string deep = std::string(33, '[') + std::string(33, ']');
  auto r = server.client().Post("/v1/takeoff", deep, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(json::parse(r->body)["type"], "urn:milstol:problem:too-deep");
  const std::string fine = std::string(30, '[') + std::string(30, ']');
  EXPECT_EQ(server.client().Post("/v1/takeoff", fine, "application/json")->status, 422);  // deep enough, wrong shape
  EXPECT_EQ(server.stop(), 0);
}

TEST(Limits, RequestsInFlightBeyondTheLimitAre503WithRetryAfter) {
  ServerProcess server({"--max-in-flight", "1", "--max-grid-cases", "100000"});
  std::vector<double> weights;
  for (int i = 0; i < 400; ++i) weights.push_back(110000 + 100.0 * i);
  const json slow = {{"aircraft_id", "milstol-1973-sample"},
                     {"weights_lb", weights},
                     {"runway_altitudes_ft", {0, 1000, 2000, 3000, 4000, 5000, 6000, 7000}},
                     {"takeoff_rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}}};
  auto pending = std::async(std::launch::async, [&] {
    return server.client().Post("/v1/performance/matrix", slow.dump(), "application/json");
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the grid is being solved now
  int shed = 0;
  for (int i = 0; i < 200 && shed == 0; ++i) {
    auto r = server.client().Post("/v1/takeoff", sample_takeoff, "application/json");
    if (r && r->status == 503) {
      ++shed;
      EXPECT_EQ(r->get_header_value("Retry-After"), "1");
      EXPECT_EQ(json::parse(r->body)["type"], "urn:milstol:problem:overloaded");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(shed, 1);
  EXPECT_EQ(server.client().Get("/healthz")->status, 200);  // health is never shed
  auto done = pending.get();
  ASSERT_TRUE(done);
  EXPECT_EQ(done->status, 200);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Limits, ComputeDeadlineEndsASolveWithAStatusNotAStuckWorker) {
  ServerProcess server({"--compute-deadline-ms", "1", "--max-grid-cases", "100000"});
  std::vector<double> weights;
  for (int i = 0; i < 50; ++i) weights.push_back(110000 + 700.0 * i);
  const json grid = {{"aircraft_id", "milstol-1973-sample"},
                     {"weights_lb", weights},
                     {"takeoff_rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}}};
  auto r = server.client().Post("/v1/performance/matrix", grid.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json answer = json::parse(r->body);
  int stopped = 0;
  for (const json& c : answer["cases"]) stopped += c["takeoff"]["status"] == "deadline_exceeded";
  EXPECT_GT(stopped, 0) << "with a 1 ms deadline some solves must be cut short";
  EXPECT_EQ(server.client().Get("/healthz")->status, 200);
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace

namespace {

// Quick requests have workers of their own: with one worker in each lane,
// takeoffs sent while two 2,000-case grids run (one solving, one queued)
// are all answered before the first grid is.
TEST(Limits, QuickRequestsDoNotQueueBehindGrids) {
  ServerProcess server({"--threads", "1", "--grid-threads", "1"});
  json grid = {{"aircraft_id", "milstol-1973-sample"},
               {"weights_lb", json::array()},
               {"runway_altitudes_ft", json::array()},
               {"atmospheres", {{{"day", "hot"}}}},
               {"takeoff_rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}},
               {"landing_rules", {{"flap_deg", 50}, {"max_sink_rate_fps", 12}}}};
  for (int i = 0; i < 40; ++i) grid["weights_lb"].push_back(110000 + 500 * i);
  for (int i = 0; i < 50; ++i) grid["runway_altitudes_ft"].push_back(100 * i);
  using Clock = std::chrono::steady_clock;
  const auto run_grid = [&] {
    auto r = server.client().Post("/v1/performance/matrix", grid.dump(), "application/json");
    EXPECT_TRUE(r && r->status == 200) << (r ? r->body.substr(0, 300) : "no answer");
    return Clock::now();
  };
  auto first = std::async(std::launch::async, run_grid);
  auto second = std::async(std::launch::async, run_grid);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // both grids sent
  httplib::Client quick = server.client();
  Clock::time_point last_quick;
  for (int i = 0; i < 5; ++i) {
    json takeoff = json::parse(sample_takeoff);
    takeoff["conditions"]["weight_lb"] = 120000 + i;  // solved, not cached
    auto r = quick.Post("/v1/takeoff", takeoff.dump(), "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    last_quick = Clock::now();
  }
  const Clock::time_point first_grid = std::min(first.get(), second.get());
  EXPECT_LT(last_quick, first_grid) << "a takeoff waited for a grid";
  EXPECT_EQ(server.stop(), 0);
}

// Idle keep-alive connections hold no worker: the front keeps them, and a
// worker only ever handles a request already read whole.
TEST(Limits, IdleKeepAliveConnectionsHoldNoWorker) {
  ServerProcess server({"--threads", "2", "--keep-alive-timeout-s", "30"});
  std::vector<httplib::Client> holders;
  for (int i = 0; i < 4; ++i) {
    holders.push_back(server.client());
    holders.back().set_keep_alive(true);
    auto r = holders.back().Post("/v1/takeoff", sample_takeoff, "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
  }
  // Four idle connections stay open on two workers; a fifth client is
  // served at once, and so is each holder again.
  const auto start = std::chrono::steady_clock::now();
  auto fifth = server.client().Post("/v1/takeoff", sample_takeoff, "application/json");
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(fifth);
  EXPECT_EQ(fifth->status, 200);
  EXPECT_LT(waited_s, 1.0) << "idle connections must not hold the workers";
  for (httplib::Client& c : holders) EXPECT_EQ(c.Get("/healthz")->status, 200);
  holders.clear();
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace
