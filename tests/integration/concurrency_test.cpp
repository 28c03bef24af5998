// Many clients at once against the real server: the same and different
// aircraft ids, results cached and not, and an aircraft store so small that
// definitions are evicted under load. Run under ThreadSanitizer in CI.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "server_process.hpp"

using nlohmann::json;
using milstol::testing_support::ServerProcess;

namespace {

TEST(Concurrency, ManyClientsSameAndDifferentIdsWithEviction) {
  ServerProcess server({"--aircraft-cache-bytes", "40000", "--result-cache-bytes", "300000", "--threads", "32"});
  constexpr int variants = 8, clients = 16, requests_per_client = 12;
  std::vector<json> definitions;
  for (int v = 0; v < variants; ++v) {
    json d = milstol::api::to_json(milstol::reference::sample_aircraft());
    d["name"] = "variant " + std::to_string(v);  // a different content hash each
    definitions.push_back(d);
  }
  std::atomic<int> server_errors{0}, failures{0}, resends{0}, ok{0};
  std::mutex answers_mutex;
  std::map<std::string, std::string> answers;  // request -> the first answer seen
  std::atomic<int> mismatches{0};

  auto client = [&](int c) {
    auto http = server.client();
    const json& definition = definitions[static_cast<size_t>(c % variants)];
    std::string id;
    for (int i = 0; i < requests_per_client; ++i) {
      // Half the requests repeat across clients (cache hits), half are new.
      const double weight = (i % 2 == 0) ? 130000.0 : 120000.0 + 100.0 * (c * requests_per_client + i);
      const json body = {{"conditions", {{"weight_lb", weight}, {"runway_altitude_ft", 2500}}},
                         {"rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}}};
      bool done = false;
      for (int attempt = 0; attempt < 4 && !done; ++attempt) {
        if (id.empty() || attempt > 0) {
          auto stored = http.Post("/v1/aircraft", definition.dump(), "application/json");
          if (!stored || stored->status >= 500) {
            ++server_errors;
            continue;
          }
          id = json::parse(stored->body)["id"];
          if (attempt > 0) ++resends;
        }
        // After two misses the store is churning: send the definition inline.
        json inline_body = body;
        inline_body["aircraft"] = definition;
        auto r = attempt < 2 ? http.Post(("/v1/aircraft/" + id + "/takeoff").c_str(), body.dump(), "application/json")
                             : http.Post("/v1/takeoff", inline_body.dump(), "application/json");
        if (!r || r->status >= 500) {
          ++server_errors;
          continue;
        }
        if (r->status == 404) continue;  // evicted: resend the definition
        if (r->status != 200) break;
        done = true;
        ++ok;
        const std::string result = json::parse(r->body)["result"].dump();
        std::lock_guard lock(answers_mutex);
        const std::string key = id + body.dump();
        auto [it, inserted] = answers.emplace(key, result);
        if (!inserted && it->second != result) ++mismatches;
      }
      if (!done) ++failures;
    }
  };
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) threads.emplace_back(client, c);
  for (auto& t : threads) t.join();

  EXPECT_EQ(server_errors.load(), 0);
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(ok.load(), clients * requests_per_client);
  auto metrics = server.client().Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->body.find("milstol_aircraft_cache_evictions_total 0\n"), std::string::npos)
      << "the small store should have evicted definitions";
  EXPECT_EQ(server.stop(), 0) << server.log().substr(0, 4000);
  RecordProperty("resends", resends.load());
}

}  // namespace
