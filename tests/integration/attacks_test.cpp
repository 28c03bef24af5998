// What an attacker tries, against the real server process: requests that
// used to end it, slow clients that used to starve it, bodies that used to
// blow its memory, a deck that ignored the deadline, request smuggling.
// docs/reliability.md lists each attack and what it gets now.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <future>
#include <memory>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "raw_connection.hpp"
#include "server_process.hpp"

using nlohmann::json;
using milstol::testing_support::RawConnection;
using milstol::testing_support::ServerProcess;
using Clock = std::chrono::steady_clock;

namespace {

// Under AddressSanitizer the server's memory is ASan's (shadow memory, a
// quarantine of freed blocks): the resident-memory figures only mean
// something in a normal build.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool memory_figures_mean_something = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool memory_figures_mean_something = false;
#else
constexpr bool memory_figures_mean_something = true;
#endif
#elif defined(__SANITIZE_THREAD__)
constexpr bool memory_figures_mean_something = false;
#else
constexpr bool memory_figures_mean_something = true;
#endif

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// One request on a new connection; its status.
int status_of(const ServerProcess& server, const std::string& request, RawConnection** keep = nullptr) {
  auto c = std::make_unique<RawConnection>(server.port());
  if (!c->send(request)) return 0;
  const int status = c->read_response();
  if (keep) *keep = c.release();
  return status;
}

double healthz_seconds(const ServerProcess& server) {
  const auto start = Clock::now();
  RawConnection c(server.port());
  c.send("GET /healthz HTTP/1.1\r\nHost: t\r\n\r\n");
  return c.read_response(5000) == 200 ? seconds_since(start) : 99.0;
}

TEST(Attacks, PathsThatAreNotUtf8Are400AndTheProcessLives) {
  ServerProcess server;
  const std::vector<std::string> targets = {"/%FF", "/%C3", "/%C0%AF", "/%ED%A0%80", "/v1/aircraft/%FF",
                                            "/v1/aircraft/%FF/takeoff"};
  for (const std::string& target : targets)
    for (const std::string method : {"GET", "POST", "PUT", "DELETE", "PATCH", "OPTIONS"})
      EXPECT_EQ(status_of(server, method + " " + target + " HTTP/1.1\r\nHost: t\r\nContent-Length: 0\r\n\r\n"), 400)
          << method << " " << target;
  // A raw 0xFF in the request line is not HTTP: 400 before routing.
  EXPECT_EQ(status_of(server, "GET /\xFF HTTP/1.1\r\nHost: t\r\n\r\n"), 400);
  EXPECT_EQ(server.client().Get("/healthz")->status, 200);
  EXPECT_EQ(server.stop(), 0) << server.log().substr(0, 4000);
}

TEST(Attacks, TwoDifferentContentLengthsAre400AndBadLengthsAreRefusedAtOnce) {
  ServerProcess server;
  EXPECT_EQ(status_of(server, "POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Length: 2\r\nContent-Length: 40\r\n\r\n{}"),
            400);
  for (const std::string length : {"-1", "99999999999999999999"}) {
    const auto start = Clock::now();
    const int status = status_of(server, "POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Length: " + length + "\r\n\r\n");
    EXPECT_EQ(status, length == "-1" ? 400 : 413);
    EXPECT_LT(seconds_since(start), 1.0) << "refused at once, not after a read timeout";
  }
  EXPECT_EQ(status_of(server, "TRACE /v1/takeoff HTTP/1.1\r\nHost: t\r\n\r\n"), 405);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Attacks, TwoHundredSlowClientsNeitherStarveTheServerNorStayForever) {
  ServerProcess server({"--header-timeout-ms", "3000", "--body-grace-ms", "1000", "--min-body-bytes-per-s", "2048"});
  // 150 connections drip their headers, a line at a time; 50 drip a body.
  std::vector<std::unique_ptr<RawConnection>> slow;
  for (int i = 0; i < 200; ++i) {
    slow.push_back(std::make_unique<RawConnection>(server.port()));
    ASSERT_TRUE(slow.back()->connected());
    slow.back()->send(i < 150 ? "POST /v1/takeoff HTTP/1.1\r\nHost: t\r\n"
                              : "POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Length: 100000\r\n\r\n{");
  }
  std::atomic<bool> dripping{true};
  std::thread drip([&] {
    for (int round = 0; dripping && round < 40; ++round) {
      for (size_t i = 0; i < slow.size(); ++i) slow[i]->send(i < 150 ? "X-Drip: 1\r\n" : " ");
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  });
  // Meanwhile the health probe and a real client are answered at once.
  double worst_healthz_s = 0;
  for (int i = 0; i < 20; ++i) {
    worst_healthz_s = std::max(worst_healthz_s, healthz_seconds(server));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_LT(worst_healthz_s, 0.1);
  const auto start = Clock::now();
  auto takeoff = server.client().Post("/v1/takeoff",
                                      R"({"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000},)"
                                      R"("rules":{"vmcg_kt":65,"vmca_kt":85}})",
                                      "application/json");
  ASSERT_TRUE(takeoff);
  EXPECT_EQ(takeoff->status, 200);
  EXPECT_LT(seconds_since(start), 1.0);
  // Past the head deadline and the body rate, every slow client is answered
  // 408 and closed.
  int timed_out = 0;
  for (auto& c : slow) timed_out += c->read_response(6000) == 408;
  dripping = false;
  drip.join();
  EXPECT_EQ(timed_out, 200);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Attacks, ConnectionsOverTheLimitGet503AtOnce) {
  ServerProcess server({"--max-connections", "20"});
  std::vector<std::unique_ptr<RawConnection>> idle;
  for (int i = 0; i < 20; ++i) idle.push_back(std::make_unique<RawConnection>(server.port()));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto start = Clock::now();
  RawConnection extra(server.port());
  EXPECT_EQ(extra.read_response(2000), 503);
  EXPECT_LT(seconds_since(start), 0.5);
  EXPECT_NE(extra.head().find("Retry-After: 1"), std::string::npos);
  idle.clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(server.client().Get("/healthz")->status, 200);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Attacks, SixtyFourMaximumSizeBodiesAtOnceStayWithinMemoryAndItComesBack) {
  ServerProcess server;
  const long before_kib = server.resident_kib();
  // The body limit (4 MiB) of the costliest JSON to hold parsed: empty objects.
  const size_t limit = 4u << 20;
  std::string body = "[";
  while (body.size() + 4 < limit) body += "{},";
  body += "{}]";
  std::vector<std::future<int>> sent;
  for (int i = 0; i < 64; ++i)
    sent.push_back(std::async(std::launch::async, [&] {
      auto c = server.client();
      auto r = c.Post("/v1/takeoff", body, "application/json");
      return r ? r->status : 0;
    }));
  int refused = 0, shed = 0;
  for (auto& f : sent) {
    const int status = f.get();
    refused += status == 413;  // too many JSON values
    shed += status == 503;     // over the bytes of bodies in flight
  }
  EXPECT_EQ(refused + shed, 64) << "every request answered";
  EXPECT_GT(refused, 0);
  const long peak_kib = server.peak_resident_kib();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // an idle moment trims the heap
  const long after_kib = server.resident_kib();
  if (memory_figures_mean_something) {
    EXPECT_LT(peak_kib, 512 * 1024) << "peak resident " << peak_kib / 1024 << " MiB";
    EXPECT_LT(after_kib, before_kib + 48 * 1024) << "before " << before_kib / 1024 << " MiB, after "
                                                  << after_kib / 1024 << " MiB, peak " << peak_kib / 1024 << " MiB";
  }
  RecordProperty("rss_before_kib", std::to_string(before_kib));
  RecordProperty("rss_peak_kib", std::to_string(peak_kib));
  RecordProperty("rss_after_kib", std::to_string(after_kib));
  EXPECT_EQ(server.stop(), 0);
}

TEST(Attacks, ADeckObeysTheComputeDeadlineAsAWhole) {
  // Twenty takeoff runs of ten weights without brakes: every case integrates
  // to its step cap. Each run alone fits in the deadline; the deck does not.
  std::ifstream in(std::string(MILSTOL_TEST_DATA_DIR) + "/sample-deck.txt");
  std::string deck(std::istreambuf_iterator<char>(in), {});
  const std::string first = "$MAIN NWT=1, WTL=135000.,";
  ASSERT_EQ(deck.rfind(first, 0), 0u);
  std::string weights;
  for (int i = 0; i < 10; ++i) weights += std::to_string(110000 + 4000 * i) + ".,";
  deck.replace(0, first.size(), "$MAIN NWT=10, WTL=" + weights);
  deck.replace(deck.find("BCOEF=0.3"), 9, "BCOEF=0.0");
  deck = deck.substr(0, deck.find("$MAIN INSEQ=6"));  // the takeoff part
  for (int run = 1; run < 20; ++run)
    deck += "$MAIN INSEQ=7, EXSEQ=5," + std::string(run == 19 ? "8" : "7") + ", HFL=" + std::to_string(run * 300) +
            ". $\n";
  ServerProcess server({"--compute-deadline-ms", "400", "--max-grid-cases", "10000"});
  const auto start = Clock::now();
  auto r = server.client().Post("/v1/decks", deck, "text/plain");
  const double took_s = seconds_since(start);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body.substr(0, 500);
  const json answer = json::parse(r->body);
  ASSERT_EQ(answer["runs"].size(), 20u);
  int cut = 0, cases = 0;
  for (const json& run : answer["runs"])
    for (const json& c : run["cases"]) {
      ++cases;
      cut += c["takeoff"]["status"] == "deadline_exceeded";
    }
  EXPECT_EQ(cases, 200);
  EXPECT_GT(cut, 0) << "the deck as a whole passes the deadline";
  EXPECT_LT(took_s, 2.0);
  EXPECT_EQ(server.stop(), 0);
}

TEST(Attacks, ThePageCarriesItsSecurityHeaders) {
  ServerProcess server;
  for (const char* path : {"/", "/app.js", "/v1/aircraft"}) {
    auto r = server.client().Get(path);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("X-Content-Type-Options"), "nosniff") << path;
    EXPECT_EQ(r->get_header_value("X-Frame-Options"), "DENY") << path;
    const std::string csp = r->get_header_value("Content-Security-Policy");
    EXPECT_NE(csp.find("default-src 'self'"), std::string::npos) << path;
    EXPECT_NE(csp.find("frame-ancestors 'none'"), std::string::npos) << path;
  }
  EXPECT_EQ(server.stop(), 0);
}

}  // namespace
