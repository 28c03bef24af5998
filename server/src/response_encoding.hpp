#pragma once
// Compression of answers: the content coding a client accepts (RFC 9110
// section 12.5.3, q-values honoured), and a bounded cache of what was
// compressed, so that an answer served again (a cached result) is compressed
// once. The coders and their levels are in compressor.hpp.
#include <memory>
#include <string>
#include <string_view>

#include "compressor.hpp"
#include "milstol/api/lru_cache.hpp"

namespace milstol::server {

// The coding to answer with: brotli or gzip when accepted with q > 0 (brotli
// first at equal q), else identity. An empty header accepts only identity.
ContentCoding accepted_coding(std::string_view accept_encoding);
const char* coding_name(ContentCoding coding);  // "br", "gzip", ""

// Below this an answer goes as it is: the coding's header would eat the gain.
inline constexpr size_t min_compressed_bytes = 1024;

class CompressionCache {
 public:
  explicit CompressionCache(size_t capacity_bytes) : cache_(capacity_bytes) {}
  // `body` compressed in `coding`, from the cache or compressed now and kept.
  // A body `solved_now` (a result the service has just solved) cannot be in the
  // cache: it is compressed without hashing it and not kept (the next
  // request for it is a result-cache hit, and that one is kept).
  std::shared_ptr<const std::string> compressed(const std::string& body, ContentCoding coding, bool solved_now = false);
  api::LruCache<std::string>::Stats stats() const { return cache_.stats(); }

 private:
  api::LruCache<std::string> cache_;  // by coding and the SHA-256 of the answer
  CompressorPool compressors_;
};

}  // namespace milstol::server
