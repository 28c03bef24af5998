#pragma once
// The coders behind Content-Encoding, with the state they need kept from one
// answer to the next: allocating and clearing a coder's tables for every
// answer cost as much as coding a small one (docs/performance.md,
// "Compression"). A Compressor codes one answer at a time; the pool lends
// one to each worker that needs it, so that no two threads share one.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

struct isal_zstream;

namespace milstol::server {

enum class ContentCoding { identity, gzip, brotli };

// Memory for one brotli encoder at a time: handed out in order and taken
// back all at once when the encoder is done, so that its tables (about
// 140 KB at quality 0) are not mapped, faulted in and unmapped per answer.
// What does not fit comes from malloc.
class BrotliArena {
 public:
  static constexpr size_t capacity_bytes = 512u << 10;
  void* allocate(size_t bytes);
  void release(void* p);
  void reset() { used_blocks_ = 0; }

 private:
  struct alignas(64) Block {
    std::byte bytes[64];
  };
  static constexpr size_t capacity_blocks = capacity_bytes / sizeof(Block);
  std::unique_ptr<Block[]> memory_;  // on first use
  size_t used_blocks_ = 0;
};

class Compressor {
 public:
  Compressor();
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  // `body` in `coding`; empty when it could not be coded (then the answer
  // goes as it is).
  std::string compress(std::string_view body, ContentCoding coding);

 private:
  std::string gzip(std::string_view body);
  std::string brotli(std::string_view body);

  std::unique_ptr<isal_zstream> gzip_stream_;
  std::vector<unsigned char> gzip_level_buffer_;
  BrotliArena brotli_arena_;
};

// Compressors lent to the threads that compress, made as they are first
// needed (at most one per thread compressing at once) and kept.
class CompressorPool {
 public:
  std::string compress(std::string_view body, ContentCoding coding);

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<Compressor>> idle_;
};

}  // namespace milstol::server
