// Compressed answers: each decodes to the very bytes of the plain answer,
// in gzip and in brotli, with Vary: Accept-Encoding, and a small answer is
// sent as it is.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "decoders.hpp"
#include "raw_connection.hpp"
#include "shared_server.hpp"

using milstol::testing_support::gunzip;
using milstol::testing_support::RawConnection;
using milstol::testing_support::ServerProcess;
using milstol::testing_support::unbrotli;

namespace {

class Compression : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess(); }
  static void TearDownTestSuite() { milstol::testing_support::stop_shared_server(server_); }
  // One POST with the given Accept-Encoding (none when empty); head and body as sent.
  static std::pair<std::string, std::string> post(const std::string& body, const std::string& accept) {
    RawConnection c(server_->port());
    std::string request = "POST /v1/takeoff HTTP/1.1\r\nHost: t\r\nContent-Type: application/json\r\nContent-Length: " +
                          std::to_string(body.size()) + "\r\n";
    if (!accept.empty()) request += "Accept-Encoding: " + accept + "\r\n";
    c.send(request + "\r\n" + body);
    EXPECT_EQ(c.read_response(), 200);
    return {c.head(), c.body()};
  }
  static inline ServerProcess* server_ = nullptr;
};

const std::string history_takeoff =
    R"({"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":135000,"runway_altitude_ft":2500,)"
    R"("atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85},"options":{"history":"all"}})";

TEST_F(Compression, GzipAndBrotliDecodeToThePlainAnswerAndVaryIsSet) {
  const auto [plain_head, plain] = post(history_takeoff, "");
  ASSERT_GT(plain.size(), 100000u);
  EXPECT_NE(plain_head.find("Vary: Accept-Encoding"), std::string::npos);
  EXPECT_EQ(plain_head.find("Content-Encoding"), std::string::npos);
  for (int round = 0; round < 2; ++round) {  // compressed now, then from the compression cache
    const auto [gzip_head, gzipped] = post(history_takeoff, "gzip");
    EXPECT_NE(gzip_head.find("Content-Encoding: gzip"), std::string::npos) << gzip_head;
    EXPECT_NE(gzip_head.find("Vary: Accept-Encoding"), std::string::npos);
    EXPECT_LT(gzipped.size(), plain.size() / 3);
    EXPECT_EQ(gunzip(gzipped), plain);
    const auto [br_head, brotlied] = post(history_takeoff, "gzip, deflate, br");
    EXPECT_NE(br_head.find("Content-Encoding: br"), std::string::npos) << br_head;
    EXPECT_EQ(unbrotli(brotlied), plain);
  }
  // A result solved for this very request (X-Cache: miss) is compressed too,
  // and gzip's the same way.
  for (const std::string coding : {"br", "gzip"}) {
    std::string fresh = history_takeoff;
    fresh.replace(fresh.find("135000"), 6, coding == "br" ? "135001" : "135002");
    const auto [fresh_head, compressed] = post(fresh, coding);
    EXPECT_NE(fresh_head.find("X-Cache: miss"), std::string::npos) << fresh_head;
    EXPECT_NE(fresh_head.find("Content-Encoding: " + coding), std::string::npos) << fresh_head;
    const auto [again_head, again] = post(fresh, "");
    EXPECT_NE(again_head.find("X-Cache: hit"), std::string::npos) << again_head;
    EXPECT_EQ(coding == "br" ? unbrotli(compressed) : gunzip(compressed), again);
  }
  // q=0 refuses a coding.
  const auto [refused_head, refused] = post(history_takeoff, "br;q=0, gzip;q=0");
  EXPECT_EQ(refused_head.find("Content-Encoding"), std::string::npos);
  EXPECT_EQ(refused, plain);
}

TEST_F(Compression, ASmallAnswerIsSentAsItIs) {
  RawConnection c(server_->port());
  c.send("GET /healthz HTTP/1.1\r\nHost: t\r\nAccept-Encoding: br\r\n\r\n");
  ASSERT_EQ(c.read_response(), 200);
  EXPECT_EQ(c.head().find("Content-Encoding"), std::string::npos);
  EXPECT_EQ(c.body(), R"({"status":"ok"})");
}

}  // namespace
