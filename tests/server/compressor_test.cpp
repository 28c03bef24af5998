// The coders behind Content-Encoding: whatever they are given decodes back
// to it byte for byte (with zlib and brotli's own decoders, not the coders'
// libraries), when one compressor is reused across sizes and codings, and
// when several threads share a pool.
#include "compressor.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <thread>
#include <vector>

#include "decoders.hpp"

namespace {

using milstol::server::BrotliArena;
using milstol::server::Compressor;
using milstol::server::CompressorPool;
using milstol::server::ContentCoding;
using milstol::testing_support::gunzip;
using milstol::testing_support::unbrotli;

std::string decoded(const std::string& coded, ContentCoding coding) {
  return coding == ContentCoding::gzip ? gunzip(coded) : unbrotli(coded);
}

// JSON-like text of about `bytes` (an answer's repetition of keys and digits).
std::string answer_like(size_t bytes) {
  std::string out = "{\"history\":[";
  for (int i = 0; out.size() < bytes; ++i)
    out += "{\"time_s\":" + std::to_string(i * 0.05) + ",\"distance_ft\":" + std::to_string(i * i * 0.731) +
           ",\"speed_kt\":" + std::to_string(i * 0.377) + "},";
  out.resize(bytes);
  return out;
}

std::string random_bytes(size_t bytes, unsigned seed) {
  std::mt19937 g(seed);
  std::string out(bytes, '\0');
  for (char& c : out) c = static_cast<char>(g());
  return out;
}

TEST(Compressor, EveryInputDecodesToItselfInBothCodings) {
  const std::vector<std::string> inputs = {"",
                                           "x",
                                           answer_like(1'700),
                                           answer_like(16u << 10),      // brotli's quality changes here
                                           answer_like((16u << 10) - 1),
                                           answer_like(76'000),
                                           answer_like(3'000'000),      // brotli's tables outgrow the arena
                                           random_bytes(200'000, 7)};   // incompressible: stored blocks
  Compressor c;  // one compressor for all of them, in turn: nothing of one run leaks into the next
  for (ContentCoding coding : {ContentCoding::gzip, ContentCoding::brotli})
    for (const std::string& in : inputs) {
      const std::string coded = c.compress(in, coding);
      ASSERT_FALSE(coded.empty()) << in.size() << " bytes";
      EXPECT_EQ(decoded(coded, coding), in) << in.size() << " bytes";
    }
  const std::string text = answer_like(76'000);
  EXPECT_LT(c.compress(text, ContentCoding::gzip).size(), text.size() / 3);
  EXPECT_LT(c.compress(text, ContentCoding::brotli).size(), text.size() / 3);
  EXPECT_EQ(c.compress(text, ContentCoding::identity), text);
}

TEST(Compressor, APoolSharedByThreadsCodesEachAnswerRight) {
  CompressorPool pool;
  std::vector<std::thread> threads;
  std::vector<int> wrong(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) {
        const std::string in = answer_like(1'000 + 5'000 * static_cast<size_t>(t * 20 + i));
        const ContentCoding coding = (t + i) % 2 ? ContentCoding::gzip : ContentCoding::brotli;
        if (decoded(pool.compress(in, coding), coding) != in) ++wrong[static_cast<size_t>(t)];
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, std::vector<int>(4, 0));
}

TEST(BrotliArena, HandsOutAlignedDisjointMemoryAndMallocsWhatDoesNotFit) {
  BrotliArena arena;
  auto* a = static_cast<unsigned char*>(arena.allocate(100));
  auto* b = static_cast<unsigned char*>(arena.allocate(1));
  EXPECT_EQ(reinterpret_cast<uintptr_t>(a) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(b) % 64, 0u);
  EXPECT_GE(b, a + 100);
  void* big = arena.allocate(BrotliArena::capacity_bytes);  // from malloc
  ASSERT_NE(big, nullptr);
  const auto start = reinterpret_cast<uintptr_t>(a), at = reinterpret_cast<uintptr_t>(big);
  EXPECT_TRUE(at < start || at >= start + BrotliArena::capacity_bytes);
  arena.release(big);  // freed now (ASan would report a leak otherwise)
  arena.release(a);
  arena.release(b);
  arena.reset();
  EXPECT_EQ(arena.allocate(100), a);  // after reset() the arena starts again at its beginning
}

}  // namespace
