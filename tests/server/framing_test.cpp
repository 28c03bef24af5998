// Request framing (RFC 9112) as the connection front applies it.
#include <gtest/gtest.h>

#include "request_framing.hpp"

using namespace milstol::server;

namespace {

struct Parsed {
  Progress progress;
  RequestHead head;
  FramingError error;
};

Parsed head_of(const std::string& text, FramingLimits limits = {}) {
  Parsed p;
  p.progress = parse_head(text, limits, p.head, p.error);
  return p;
}

TEST(Framing, ASimpleRequest) {
  const Parsed p = head_of("POST /v1/takeoff?x=1 HTTP/1.1\r\nHost: a\r\nContent-Length: 2\r\n\r\n{}");
  ASSERT_EQ(p.progress, Progress::complete);
  EXPECT_EQ(p.head.method, "POST");
  EXPECT_EQ(p.head.path(), "/v1/takeoff");
  EXPECT_EQ(p.head.content_length, 2u);
  EXPECT_EQ(p.head.head_bytes, 61u);
  ASSERT_EQ(p.head.headers.size(), 2u);
  EXPECT_EQ(p.head.headers[0], std::make_pair(std::string("Host"), std::string("a")));
}

TEST(Framing, IncompleteUntilTheBlankLine) {
  EXPECT_EQ(head_of("GET / HTTP/1.1\r\nHost: a\r\n").progress, Progress::incomplete);
  EXPECT_EQ(head_of("GET / HT").progress, Progress::incomplete);
  EXPECT_EQ(head_of("GET / HTTP/1.1\nHost: a\n\n").progress, Progress::complete);  // bare LF is accepted
}

TEST(Framing, ContentLengthRules) {
  // Two different values: request smuggling relies on them (RFC 9112 section 6.3).
  Parsed p = head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 5\r\nContent-Length: 6\r\n\r\n");
  ASSERT_EQ(p.progress, Progress::refused);
  EXPECT_EQ(p.error.status, 400);
  EXPECT_NE(p.error.detail.find("two different Content-Length"), std::string::npos);
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 5, 6\r\n\r\n").error.status, 400);
  // The same value repeated is one value.
  p = head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 5\r\nContent-Length: 5\r\n\r\n");
  ASSERT_EQ(p.progress, Progress::complete);
  EXPECT_EQ(p.head.content_length, 5u);
  // Not a number: 400 at once; a number past the limit: 413 at once.
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: -1\r\n\r\n").error.status, 400);
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 0x10\r\n\r\n").error.status, 400);
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 99999999999999999999\r\n\r\n").error.status, 413);
  FramingLimits small;
  small.max_body_bytes = 100;
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 101\r\n\r\n", small).error.status, 413);
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nContent-Length: 100\r\n\r\n", small).progress, Progress::complete);
}

TEST(Framing, TransferEncodingRules) {
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nTransfer-Encoding: chunked\r\nContent-Length: 5\r\n\r\n").error.status,
            400);
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nTransfer-Encoding: gzip\r\n\r\n").error.status, 501);
  EXPECT_EQ(head_of("POST / HTTP/1.1\r\nHost: a\r\nTransfer-Encoding: gzip, chunked\r\n\r\n").error.status, 400);
  EXPECT_EQ(head_of("POST / HTTP/1.0\r\nTransfer-Encoding: chunked\r\n\r\n").error.status, 400);
  const Parsed p = head_of("POST / HTTP/1.1\r\nHost: a\r\nTransfer-Encoding: Chunked\r\n\r\n");
  ASSERT_EQ(p.progress, Progress::complete);
  EXPECT_TRUE(p.head.chunked);
  EXPECT_FALSE(p.head.content_length.has_value());
}

TEST(Framing, MalformedHeadsAreRefusedWithTheirStatus) {
  const auto status = [](const std::string& text) { return head_of(text).error.status; };
  EXPECT_EQ(status("GET / HTTP/1.1\r\nHost : a\r\n\r\n"), 400);         // space before the colon
  EXPECT_EQ(status("GET / HTTP/1.1\r\nHost: a\r\n folded\r\n\r\n"), 400);  // obs-fold
  EXPECT_EQ(status("GET / HTTP/1.1\r\n\r\n"), 400);                     // no Host
  EXPECT_EQ(status("GET / HTTP/1.1\r\nHost: a\r\nHost: b\r\n\r\n"), 400);
  EXPECT_EQ(status("GET / HTTP/1.1\r\nHost: a\rb\r\n\r\n"), 400);       // bare CR
  EXPECT_EQ(status("GET /\xFF HTTP/1.1\r\nHost: a\r\n\r\n"), 400);      // raw byte in the target
  EXPECT_EQ(status("GET / x HTTP/1.1\r\nHost: a\r\n\r\n"), 400);
  EXPECT_EQ(status("GET / HTTP/2.0\r\nHost: a\r\n\r\n"), 505);
  EXPECT_EQ(status("BREW / HTTP/1.1\r\nHost: a\r\n\r\n"), 501);
  EXPECT_EQ(status("CONNECT a:443 HTTP/1.1\r\nHost: a\r\n\r\n"), 501);
  EXPECT_EQ(status("POST / HTTP/1.1\r\nHost: a\r\nExpect: teapot\r\n\r\n"), 417);
  EXPECT_EQ(status("GET /" + std::string(9000, 'a') + " HTTP/1.1\r\nHost: a\r\n\r\n"), 414);
  EXPECT_EQ(status("GET /" + std::string(9000, 'a')), 414);  // no line end yet, and already too long
  std::string many = "GET / HTTP/1.1\r\nHost: a\r\n";
  for (int i = 0; i < 101; ++i) many += "X-" + std::to_string(i) + ": v\r\n";
  EXPECT_EQ(status(many + "\r\n"), 431);
  EXPECT_EQ(status("GET / HTTP/1.1\r\nHost: a\r\nX: " + std::string(40000, 'v')), 431);
  EXPECT_EQ(status("GET / HTTP/1.1\r\nHost: a\r\nX: " + std::string(9000, 'v') + "\r\n\r\n"), 400);  // one field over 8 KiB
  EXPECT_EQ(head_of("GET / HTTP/1.1\r\nHost: a\r\nX: " + std::string(8000, 'v') + "\r\n\r\n").progress, Progress::complete);
  // A Latin-1 byte is allowed by the grammar (obs-text); UTF-8 is checked after routing.
  EXPECT_EQ(head_of("GET / HTTP/1.1\r\nHost: a\r\nX: \xE9\r\n\r\n").progress, Progress::complete);
}

TEST(Framing, ChunkedBodiesDecodeInPieces) {
  const std::string body = "4;ext=1\r\nWiki\r\n5\r\npedia\r\nE\r\n in\r\n\r\nchunks.\r\n0\r\nTrailer: x\r\n\r\nNEXT";
  // Fed one byte at a time, as the slowest client would send it.
  ChunkedDecoder decoder(1000);
  std::string in, out;
  Progress p = Progress::incomplete;
  for (char c : body) {
    in += c;
    FramingError error;
    size_t consumed = 0;
    p = decoder.feed(in, out, consumed, error);
    in.erase(0, consumed);
    ASSERT_NE(p, Progress::refused) << error.detail;
    if (p == Progress::complete) break;
  }
  EXPECT_EQ(p, Progress::complete);
  EXPECT_EQ(out, "Wikipedia in\r\n\r\nchunks.");
  EXPECT_EQ(in, "");  // "NEXT" was never fed: the decoder stopped at its end
}

TEST(Framing, ChunkedBodiesPastTheLimitOrMalformedAreRefused) {
  const auto refusal = [](const std::string& text, size_t limit) {
    ChunkedDecoder decoder(limit);
    std::string out;
    FramingError error;
    size_t consumed = 0;
    decoder.feed(text, out, consumed, error);
    return error.status;
  };
  EXPECT_EQ(refusal("5\r\nhello\r\n5\r\nworld\r\n0\r\n\r\n", 8), 413);
  EXPECT_EQ(refusal("zz\r\nhello\r\n", 100), 400);
  EXPECT_EQ(refusal("3\r\nhello\r\n", 100), 400);  // data longer than its size
  EXPECT_EQ(refusal("FFFFFFFFFFFFFFFFFF\r\n", 100), 400);
}

TEST(Framing, TheAssemblerSplitsPipelinedRequests) {
  RequestAssembler a(FramingLimits{});
  std::string in =
      "POST /a HTTP/1.1\r\nHost: h\r\nContent-Length: 3\r\n\r\nabc"
      "POST /b HTTP/1.1\r\nHost: h\r\nTransfer-Encoding: chunked\r\n\r\n2\r\nxy\r\n0\r\n\r\n"
      "GET /c HTTP/1.1\r\nHost: h\r\n\r\n";
  std::vector<FramedRequest> requests;
  for (;;) {
    FramingError error;
    const auto step = a.step(in, error);
    ASSERT_NE(step, RequestAssembler::Step::refused) << error.detail;
    if (step == RequestAssembler::Step::need_more) break;
    if (step == RequestAssembler::Step::request_ready) requests.push_back(a.take());
  }
  ASSERT_EQ(requests.size(), 3u);
  EXPECT_EQ(requests[0].head.target, "/a");
  EXPECT_EQ(requests[0].body, "abc");
  EXPECT_EQ(requests[1].head.target, "/b");
  EXPECT_EQ(requests[1].body, "xy");  // decoded from its chunks
  EXPECT_EQ(requests[2].head.method, "GET");
  EXPECT_EQ(requests[2].body, "");
}

}  // namespace
