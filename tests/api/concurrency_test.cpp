// The service from many threads at once, in process (ThreadSanitizer sees
// both sides): identical answers, and the caches stay within their bounds.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "milstol/api/service.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"

using namespace milstol::api;
using nlohmann::json;

namespace {

TEST(ServiceConcurrency, ThreadsShareNothingButTheCaches) {
  ServiceConfig config;
  config.result_cache_bytes = 50000;
  config.aircraft_cache_bytes = 30000;
  config.matrix_threads = 2;
  Service service(config);
  const std::string takeoff =
      json{{"aircraft_id", Service::sample_aircraft_id},
           {"conditions", {{"weight_lb", 133000}, {"runway_altitude_ft", 1000}}},
           {"rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}}}
          .dump();
  const std::string expected = json::parse(service.takeoff(takeoff).body)["result"].dump();
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 8; ++i) {
        if (json::parse(service.takeoff(takeoff).body)["result"].dump() != expected) ++mismatches;
        json d = milstol::api::to_json(milstol::reference::sample_aircraft());
        d["name"] = "thread " + std::to_string(t) + " " + std::to_string(i % 3);
        service.post_aircraft(d.dump());
        json landing = {{"aircraft_id", Service::sample_aircraft_id},
                        {"conditions", {{"weight_lb", 120000 + 1000 * t + i}}},
                        {"rules", json::object()}};
        service.landing(landing.dump());
        if (i == 3) {
          json m = {{"aircraft_id", Service::sample_aircraft_id},
                    {"weights_lb", {125000, 130000 + t}},
                    {"takeoff_rules", {{"vmcg_kt", 65}}}};
          service.matrix(m.dump());
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
  const ServiceStats stats = service.stats();
  EXPECT_LE(stats.result_cache.bytes, config.result_cache_bytes);
  EXPECT_LE(stats.aircraft_cache.bytes, config.aircraft_cache_bytes);
  EXPECT_GT(stats.result_cache.evictions + stats.aircraft_cache.evictions, 0u);
}

}  // namespace
