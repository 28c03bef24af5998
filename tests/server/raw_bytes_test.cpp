// The whole server on raw request bytes (HttpServer::serve_bytes): the same
// framing, routing, handlers, error paths and logger as a connection.
#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "http_server.hpp"
#include "route_table.hpp"

using nlohmann::json;
using namespace milstol;

namespace {

class RawBytes : public ::testing::Test {
 protected:
  RawBytes() : service_(config_.service), server_(config_, service_, logger()) {}
  static std::shared_ptr<spdlog::logger> logger() {
    auto log = std::make_shared<spdlog::logger>("raw-bytes-test", std::make_shared<spdlog::sinks::null_sink_mt>());
    log->set_level(spdlog::level::info);  // the request log line is built and formatted
    return log;
  }
  std::string serve(const std::string& bytes) { return server_.serve_bytes(bytes); }
  static int status_of(const std::string& response) {
    return response.rfind("HTTP/1.1 ", 0) == 0 ? std::stoi(response.substr(9, 3)) : 0;
  }
  static json body_of(const std::string& response) {
    const auto at = response.find("\r\n\r\n");
    return json::parse(response.substr(at + 4));
  }
  static std::string post(const std::string& path, const std::string& body,
                          const std::string& type = "application/json") {
    return "POST " + path + " HTTP/1.1\r\nHost: t\r\nContent-Type: " + type +
           "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  }

  server::ServerConfig config_;
  api::Service service_;
  server::HttpServer server_;
};

TEST_F(RawBytes, PathsThatAreNotUtf8AreA400ForEveryMethod) {
  for (const std::string target : {"/%FF", "/%C3", "/%C0%AF", "/%ED%A0%80", "/v1/aircraft/%FF",
                                   "/v1/aircraft/%FE/takeoff", "/v1/%FF/x"}) {
    for (const std::string method : {"GET", "POST", "PUT", "DELETE", "OPTIONS", "PATCH", "TRACE", "HEAD"}) {
      const std::string r = serve(method + " " + target + " HTTP/1.1\r\nHost: t\r\nContent-Length: 0\r\n\r\n");
      ASSERT_EQ(status_of(r), 400) << method << " " << target << "\n" << r;
      if (method != "HEAD") {
        EXPECT_EQ(body_of(r)["type"], "urn:milstol:problem:invalid-utf8") << r;
      }
    }
  }
  // The server still answers.
  EXPECT_EQ(status_of(serve("GET /healthz HTTP/1.1\r\nHost: t\r\n\r\n")), 200);
}

TEST_F(RawBytes, QueriesAndHeadersThatAreNotUtf8AreA400NamingWhere) {
  std::string r = serve(post("/v1/charts?format=%FF", "{}"));
  ASSERT_EQ(status_of(r), 400);
  EXPECT_NE(body_of(r)["detail"].get<std::string>().find("query parameter format"), std::string::npos);
  r = serve(post("/v1/takeoff", "{}", "application/\xFFjson"));
  ASSERT_EQ(status_of(r), 400);
  EXPECT_NE(body_of(r)["detail"].get<std::string>().find("header Content-Type"), std::string::npos);
}

TEST_F(RawBytes, BodiesThatAreNotUtf8AreA400WithTheirByte) {
  std::string r = serve(post("/v1/takeoff", "{\"aircraft_id\":\"\xFF\"}"));
  ASSERT_EQ(status_of(r), 400);
  EXPECT_EQ(body_of(r)["type"], "urn:milstol:problem:invalid-utf8");
  EXPECT_EQ(body_of(r)["detail"].get<std::string>().rfind("byte 16:", 0), 0u);
  r = serve(post("/v1/takeoff", "{\"\xFF\":1}"));
  EXPECT_EQ(status_of(r), 400);
  r = serve(post("/v1/decks", "\xFFMILSTOL", "text/plain"));
  ASSERT_EQ(status_of(r), 400);
  EXPECT_EQ(body_of(r)["line"], 1);
  r = serve(post("/v1/decks", "TITLE ONE\nTITLE \xE9 TWO\n", "text/plain"));
  ASSERT_EQ(status_of(r), 400);
  EXPECT_EQ(body_of(r)["line"], 2);
  EXPECT_NE(body_of(r)["detail"].get<std::string>().find("column 7"), std::string::npos);
}

TEST_F(RawBytes, ANumberBeyondADoubleNamesItsField) {
  const std::string r =
      serve(post("/v1/takeoff", R"({"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":-1e309}})"));
  ASSERT_EQ(status_of(r), 422);
  EXPECT_EQ(body_of(r)["pointer"], "/conditions/weight_lb");
}

TEST_F(RawBytes, ProtocolAbusesGetTheirStatusAtOnce) {
  EXPECT_EQ(status_of(serve("POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Length: 5\r\nContent-Length: 9\r\n\r\n")),
            400);
  EXPECT_EQ(status_of(serve("POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Length: -1\r\n\r\n")), 400);
  EXPECT_EQ(status_of(serve("POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Length: 99999999999999999999\r\n\r\n")),
            413);
  const std::string trace = serve("TRACE /v1/takeoff HTTP/1.1\r\nHost: t\r\n\r\n");
  EXPECT_EQ(status_of(trace), 405);
  EXPECT_NE(trace.find("Allow: POST\r\n"), std::string::npos);
  EXPECT_EQ(status_of(serve("OPTIONS /v1/aircraft HTTP/1.1\r\nHost: t\r\n\r\n")), 204);
  EXPECT_EQ(status_of(serve("BREW / HTTP/1.1\r\nHost: t\r\n\r\n")), 501);
}

TEST_F(RawBytes, AnIdThatIsOneSegmentAsSentIsAnUnknownAircraft) {
  std::string r = serve("GET /v1/aircraft/..%2F HTTP/1.1\r\nHost: t\r\n\r\n");
  ASSERT_EQ(status_of(r), 404);
  EXPECT_EQ(body_of(r)["type"], "urn:milstol:problem:unknown-aircraft");
  r = serve("GET /v1/aircraft/a/b/c HTTP/1.1\r\nHost: t\r\n\r\n");
  ASSERT_EQ(status_of(r), 404);
  EXPECT_EQ(body_of(r)["type"], "urn:milstol:problem:not-found");
}

TEST_F(RawBytes, PipelinedRequestsAreAnsweredInOrderWithSecurityHeaders) {
  const std::string r = serve(
      "GET /healthz HTTP/1.1\r\nHost: t\r\n\r\nGET /readyz HTTP/1.1\r\nHost: t\r\n\r\nGET / HTTP/1.1\r\nHost: t\r\n"
      "Connection: close\r\n\r\nGET /healthz HTTP/1.1\r\nHost: t\r\n\r\n");
  const auto first = r.find("{\"status\":\"ok\"}");
  const auto second = r.find("{\"status\":\"ready\"}");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_NE(r.find("<!doctype html>"), std::string::npos);
  EXPECT_EQ(r.find("{\"status\":\"ok\"}", second), std::string::npos) << "nothing after Connection: close";
  EXPECT_NE(r.find("Content-Security-Policy: default-src 'self'"), std::string::npos);
  EXPECT_NE(r.find("X-Content-Type-Options: nosniff"), std::string::npos);
  EXPECT_NE(r.find("frame-ancestors 'none'"), std::string::npos);
}

// Each answer gets an id of its own (sixteen hex digits) unless the client
// sent a valid one, which is echoed.
TEST_F(RawBytes, EveryAnswerHasItsOwnRequestId) {
  std::string requests;
  for (int i = 0; i < 200; ++i) requests += "GET /healthz HTTP/1.1\r\nHost: t\r\n\r\n";
  requests += "GET /healthz HTTP/1.1\r\nHost: t\r\nX-Request-Id: mine-1\r\n\r\n";
  const std::string r = serve(requests);
  std::set<std::string> ids;
  std::vector<std::string> order;
  const std::string header = "X-Request-Id: ";
  for (size_t at = r.find(header); at != std::string::npos; at = r.find(header, at + 1)) {
    const size_t start = at + header.size();
    order.push_back(r.substr(start, r.find("\r\n", start) - start));
    ids.insert(order.back());
  }
  ASSERT_EQ(order.size(), 201u);
  EXPECT_EQ(ids.size(), 201u);
  EXPECT_EQ(order.back(), "mine-1");
  for (size_t i = 0; i + 1 < order.size(); ++i)
    EXPECT_EQ(order[i].find_first_not_of("0123456789abcdef"), std::string::npos) << order[i];
  for (size_t i = 0; i + 1 < order.size(); ++i) EXPECT_EQ(order[i].size(), 16u);
}

// Every route, every kind of client text: a byte that is not UTF-8 in the
// path's {...} segment, a query parameter, a header, a JSON string and a JSON
// key (or a deck) is a 400 invalid-utf8, never a 500 and never a crash.
TEST_F(RawBytes, EveryRouteRefusesTextThatIsNotUtf8InEveryPlace) {
  int checked = 0;
  for (const server::RouteEntry& route : server::expanded_routes()) {
    std::string path = route.path;
    const auto brace = path.find('{');
    const bool post = route.method == "POST";
    const auto request = [&](const std::string& target, const std::string& header, const std::string& body) {
      std::string r = route.method + " " + target + " HTTP/1.1\r\nHost: t\r\n" + header;
      if (post) r += "Content-Type: " + std::string(route.body == server::BodyKind::deck ? "text/plain" : "application/json") +
                     "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
      return r + "\r\n" + (post ? body : "");
    };
    if (brace != std::string::npos) path.replace(brace, path.find('}') - brace + 1, "x");
    std::vector<std::string> attempts = {request(path + "?format=%C3", "", "{}"),
                                         request(path, "X-Note: caf\xE9\r\n", "{}")};
    if (brace != std::string::npos) {
      std::string bad = route.path;
      bad.replace(brace, bad.find('}') - brace + 1, "%ED%A0%80");
      attempts.push_back(request(bad, "", "{}"));
    }
    if (post && route.body == server::BodyKind::json) {
      attempts.push_back(request(path, "", "{\"aircraft_id\":\"\xC0\xAF\"}"));
      attempts.push_back(request(path, "", "{\"\xFF\":1}"));
    }
    if (post && route.body == server::BodyKind::deck) attempts.push_back(request(path, "", "TITLE \xE9\n"));
    for (const std::string& a : attempts) {
      const std::string r = serve(a);
      ASSERT_EQ(status_of(r), 400) << route.method << " " << route.path << "\n" << a.substr(0, 200) << "\n" << r;
      EXPECT_NE(r.find("urn:milstol:problem:invalid-utf8"), std::string::npos) << r;
      ++checked;
    }
  }
  EXPECT_GT(checked, 80);
}

}  // namespace
