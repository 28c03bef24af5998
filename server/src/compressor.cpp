#include "compressor.hpp"

#include <brotli/encode.h>
#include <isa-l/igzip_lib.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace milstol::server {
namespace {

// The fast end of each coding (measured on this service's answers,
// docs/performance.md "Compression"): compressing is to add little to a
// request the service answers in a millisecond or two. Brotli's quality 1
// below 16 KiB, quality 0 from there (on the 76 KB sample history 0.18 ms
// against 0.23 ms, for 12 % more bytes); gzip is ISA-L's level 1, 3.8 times
// as fast as zlib's level 1 on that history for 7 % fewer bytes.
int brotli_quality(size_t bytes) { return bytes >= (16u << 10) ? 0 : 1; }
constexpr int gzip_level = 1;

void* arena_allocate(void* arena, size_t bytes) { return static_cast<BrotliArena*>(arena)->allocate(bytes); }
void arena_release(void* arena, void* p) { static_cast<BrotliArena*>(arena)->release(p); }

}  // namespace

void* BrotliArena::allocate(size_t bytes) {
  const size_t blocks = bytes / sizeof(Block) + 1;
  if (bytes >= capacity_bytes || blocks > capacity_blocks - used_blocks_) return std::malloc(bytes);
  if (!memory_) memory_ = std::make_unique_for_overwrite<Block[]>(capacity_blocks);
  void* p = memory_.get() + used_blocks_;
  used_blocks_ += blocks;
  return p;
}

void BrotliArena::release(void* p) {
  const auto at = reinterpret_cast<uintptr_t>(p), start = reinterpret_cast<uintptr_t>(memory_.get());
  if (memory_ && at >= start && at < start + capacity_bytes) return;  // taken back by reset()
  std::free(p);
}

Compressor::Compressor() : gzip_stream_(std::make_unique<isal_zstream>()), gzip_level_buffer_(ISAL_DEF_LVL1_DEFAULT) {}

Compressor::~Compressor() = default;

std::string Compressor::compress(std::string_view body, ContentCoding coding) {
  if (coding == ContentCoding::brotli) return brotli(body);
  if (coding == ContentCoding::gzip) return gzip(body);
  return std::string(body);
}

std::string Compressor::gzip(std::string_view in) {
  if (in.size() > std::numeric_limits<uint32_t>::max() / 2) return {};
  isal_zstream& s = *gzip_stream_;
  isal_deflate_init(&s);
  s.level = gzip_level;
  s.level_buf = gzip_level_buffer_.data();
  s.level_buf_size = static_cast<uint32_t>(gzip_level_buffer_.size());
  s.gzip_flag = IGZIP_GZIP;
  s.end_of_stream = 1;
  s.flush = NO_FLUSH;
  // Stored blocks cost 5 bytes per 64 KiB: this holds any input.
  std::string out(in.size() + in.size() / 64 + 1024, '\0');
  s.next_in = reinterpret_cast<uint8_t*>(const_cast<char*>(in.data()));
  s.avail_in = static_cast<uint32_t>(in.size());
  s.next_out = reinterpret_cast<uint8_t*>(out.data());
  s.avail_out = static_cast<uint32_t>(out.size());
  if (isal_deflate(&s) != COMP_OK || s.internal_state.state != ZSTATE_END) return {};
  out.resize(s.total_out);
  return out;
}

std::string Compressor::brotli(std::string_view in) {
  brotli_arena_.reset();
  BrotliEncoderState* s = BrotliEncoderCreateInstance(arena_allocate, arena_release, &brotli_arena_);
  if (!s) return {};
  BrotliEncoderSetParameter(s, BROTLI_PARAM_QUALITY, static_cast<uint32_t>(brotli_quality(in.size())));
  BrotliEncoderSetParameter(s, BROTLI_PARAM_MODE, BROTLI_MODE_TEXT);
  BrotliEncoderSetParameter(s, BROTLI_PARAM_SIZE_HINT, static_cast<uint32_t>(std::min<size_t>(in.size(), 1u << 30)));
  std::string out(BrotliEncoderMaxCompressedSize(in.size()), '\0');
  size_t available_in = in.size(), available_out = out.size();
  const auto* next_in = reinterpret_cast<const uint8_t*>(in.data());
  auto* next_out = reinterpret_cast<uint8_t*>(out.data());
  const bool done = out.size() > 0 &&
                    BrotliEncoderCompressStream(s, BROTLI_OPERATION_FINISH, &available_in, &next_in, &available_out,
                                                &next_out, nullptr) &&
                    BrotliEncoderIsFinished(s);
  BrotliEncoderDestroyInstance(s);
  if (!done) return {};
  out.resize(out.size() - available_out);
  return out;
}

std::string CompressorPool::compress(std::string_view body, ContentCoding coding) {
  std::unique_ptr<Compressor> c;
  {
    std::lock_guard lock(mutex_);
    if (!idle_.empty()) {
      c = std::move(idle_.back());
      idle_.pop_back();
    }
  }
  if (!c) c = std::make_unique<Compressor>();
  std::string out = c->compress(body, coding);
  std::lock_guard lock(mutex_);
  idle_.push_back(std::move(c));
  return out;
}

}  // namespace milstol::server
