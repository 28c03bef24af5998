// The request as the routes see it (decoded path and query, headers without
// case) and the response's bytes on the wire.
#include <gtest/gtest.h>

#include "http_request.hpp"
#include "http_response.hpp"
#include "text_lists.hpp"

namespace milstol::server {
namespace {

FramedRequest framed(const std::string& method, const std::string& target, const std::string& version,
                     std::vector<std::pair<std::string, std::string>> headers, std::string body = "") {
  FramedRequest r;
  r.head.method = method;
  r.head.target = target;
  r.head.version = version;
  r.head.headers = std::move(headers);
  r.body = std::move(body);
  return r;
}

TEST(PercentDecode, DecodesPairsOfHexDigitsAndLeavesTheRest) {
  EXPECT_EQ(percent_decode("/v1/aircraft/a%2Fb", false), "/v1/aircraft/a/b");
  EXPECT_EQ(percent_decode("%41%6a%4A", false), "AjJ");
  EXPECT_EQ(percent_decode("100%", false), "100%");      // nothing after it
  EXPECT_EQ(percent_decode("%4", false), "%4");          // one digit only
  EXPECT_EQ(percent_decode("%zz%41", false), "%zzA");    // not hex
  EXPECT_EQ(percent_decode("a+b", false), "a+b");        // a path keeps its '+'
  EXPECT_EQ(percent_decode("a+b%2B", true), "a b+");     // a query's '+' is a space
  EXPECT_EQ(percent_decode("%FF", false), std::string(1, '\xFF'));  // bytes, checked for UTF-8 later
}

TEST(HttpRequest, PathAndQueryAreDecodedOnce) {
  const FramedRequest f = framed("GET", "/v1/charts%2Fx?format=csv&table=weight%2Dlimits&flag&=v&a=1&a=2", "HTTP/1.1", {});
  const HttpRequest r(f);
  EXPECT_EQ(r.path(), "/v1/charts/x");
  EXPECT_EQ(r.target(), f.head.target);
  EXPECT_EQ(r.param("format"), "csv");
  EXPECT_EQ(r.param("table"), "weight-limits");
  EXPECT_TRUE(r.has_param("flag"));
  EXPECT_EQ(r.param("flag"), "");
  EXPECT_EQ(r.param("a"), "1");  // the first of two
  EXPECT_FALSE(r.has_param("missing"));
  EXPECT_EQ(r.param(""), "v");  // "=v": a parameter with an empty name
  EXPECT_EQ(r.params().size(), 6u);
}

TEST(HttpRequest, HeaderNamesCompareWithoutCase) {
  const FramedRequest f = framed("POST", "/v1/takeoff", "HTTP/1.1",
                                 {{"Host", "h"}, {"content-TYPE", "application/json"}, {"If-None-Match", "\"a\""}}, "{}");
  const HttpRequest r(f);
  EXPECT_EQ(r.header("Content-Type"), "application/json");
  EXPECT_EQ(r.header("if-none-match"), "\"a\"");
  EXPECT_TRUE(r.has_header("HOST"));
  EXPECT_FALSE(r.has_header("Accept"));
  EXPECT_EQ(r.header("Accept"), "");
  EXPECT_EQ(r.body(), "{}");
}

TEST(HttpRequest, WhetherTheConnectionCloses) {
  const auto closes = [](const std::string& version, std::vector<std::pair<std::string, std::string>> headers) {
    const FramedRequest f = framed("GET", "/", version, std::move(headers));
    return HttpRequest(f).closes_connection();
  };
  EXPECT_FALSE(closes("HTTP/1.1", {}));
  EXPECT_TRUE(closes("HTTP/1.1", {{"Connection", "close"}}));
  EXPECT_TRUE(closes("HTTP/1.1", {{"connection", "Upgrade, Close"}}));
  EXPECT_FALSE(closes("HTTP/1.1", {{"Connection", "closed"}}));  // a token, not a prefix
  EXPECT_TRUE(closes("HTTP/1.0", {}));
  EXPECT_FALSE(closes("HTTP/1.0", {{"Connection", "Keep-Alive"}}));
}

TEST(TextLists, PiecesBetweenSeparators) {
  std::vector<std::string> pieces;
  for_each_piece("a,,b ,", ',', [&](std::string_view p) { pieces.emplace_back(p); });
  EXPECT_EQ(pieces, (std::vector<std::string>{"a", "", "b "}));
  pieces.clear();
  for_each_piece("", ',', [&](std::string_view p) { pieces.emplace_back(p); });
  EXPECT_TRUE(pieces.empty());
}

TEST(TextLists, AsciiCaseAndBlanks) {
  EXPECT_EQ(ascii_lower("Content-TYPE: Text/Plain \xC3\x84"), "content-type: text/plain \xC3\x84");  // UTF-8 bytes kept
  EXPECT_TRUE(equal_without_case("Accept-Encoding", "accept-ENCODING"));
  EXPECT_FALSE(equal_without_case("Accept", "Accept "));
  EXPECT_EQ(trim_blanks(" \t a b \t"), "a b");
  EXPECT_EQ(trim_blanks(" \t "), "");
}

TEST(TextLists, WeightedItemsOfAnAcceptHeader) {
  using Items = std::vector<std::pair<std::string, double>>;
  EXPECT_EQ(weighted_items("Text/CSV;q=0.5, application/json"), (Items{{"text/csv", 0.5}, {"application/json", 1.0}}));
  EXPECT_EQ(weighted_items("gzip; level=1; Q=0.25 ,, br;q=0"), (Items{{"gzip", 0.25}, {"br", 0.0}}));
  EXPECT_EQ(weighted_items("br;q=abc, gzip;q=-1, x;q=0.5x"), (Items{{"br", 0.0}, {"gzip", 0.0}, {"x", 0.0}}));
  EXPECT_TRUE(weighted_items(" , ;q=1").empty());
}

TEST(HttpResponse, StatusLineHeadersLengthAndBody) {
  HttpResponse r;
  r.set_header("X-Request-Id", "abc");
  r.set_body("{\"a\":1}", "application/json");
  r.set_header("x-request-id", "def");  // replaces, keeping its place
  std::string out;
  append_response(out, r, false, "Keep-Alive: timeout=5\r\n");
  EXPECT_EQ(out,
            "HTTP/1.1 200 OK\r\nX-Request-Id: def\r\nContent-Type: application/json\r\nContent-Length: 7\r\n"
            "Keep-Alive: timeout=5\r\n\r\n{\"a\":1}");
}

TEST(HttpResponse, HeadKeepsTheLengthAndDropsTheBody) {
  HttpResponse r;
  r.status = 422;
  r.shared_body = std::make_shared<const std::string>("0123456789");
  std::string out;
  append_response(out, r, true, "Connection: close\r\n");
  EXPECT_EQ(out, "HTTP/1.1 422 Unprocessable Content\r\nContent-Length: 10\r\nConnection: close\r\n\r\n");
}

TEST(HttpResponse, NoContentAndNotModifiedHaveNoLengthNorBody) {
  for (const int status : {204, 304}) {
    HttpResponse r;
    r.status = status;
    r.body = "ignored";
    std::string out;
    append_response(out, r, false, "");
    EXPECT_EQ(out, "HTTP/1.1 " + std::to_string(status) + " " + reason_phrase(status) + "\r\n\r\n");
  }
}

}  // namespace
}  // namespace milstol::server
