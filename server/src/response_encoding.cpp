#include "response_encoding.hpp"

#include <brotli/encode.h>
#include <zlib.h>

#include <cstdlib>

#include "milstol/api/hashing.hpp"
#include "text_lists.hpp"

namespace milstol::server {
namespace {

// The fast end of each coding (measured on this service's answers,
// docs/performance.md "Side by side"): brotli's quality 4 and gzip's level 6
// took 3-5x and 2x the time of quality 1 and level 1 on answers of 2 to
// 93 KB for 8-20 % fewer bytes, and compressing is to add little to a
// request the service answers in a millisecond or two. From 16 KiB (answers
// with a history) brotli goes to quality 0: on the 76 KB sample history
// 0.21 ms against 0.44 ms, for 12 % more bytes (19,847 against 17,676).
int brotli_quality(size_t bytes) { return bytes >= (16u << 10) ? 0 : 1; }
int gzip_level(size_t) { return 1; }

std::string brotli(std::string_view in) {
  size_t size = BrotliEncoderMaxCompressedSize(in.size());
  std::string out(size, '\0');
  if (!BrotliEncoderCompress(brotli_quality(in.size()), BROTLI_DEFAULT_WINDOW, BROTLI_MODE_TEXT, in.size(),
                             reinterpret_cast<const uint8_t*>(in.data()), &size, reinterpret_cast<uint8_t*>(out.data())))
    return {};
  out.resize(size);
  return out;
}

std::string gzip(std::string_view in) {
  z_stream s{};
  if (deflateInit2(&s, gzip_level(in.size()), Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) return {};
  std::string out(deflateBound(&s, static_cast<uLong>(in.size())), '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  s.avail_in = static_cast<uInt>(in.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = static_cast<uInt>(out.size());
  const int done = deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  return done == Z_STREAM_END ? out : std::string();
}

}  // namespace

ContentCoding accepted_coding(std::string_view header) {
  double brotli_q = 0, gzip_q = 0, any_q = 0;
  bool brotli_named = false, gzip_named = false;
  for (const auto& [coding, q] : weighted_items(header)) {
    if (coding == "br") brotli_q = q, brotli_named = true;
    else if (coding == "gzip" || coding == "x-gzip") gzip_q = q, gzip_named = true;
    else if (coding == "*") any_q = q;
  }
  // "*" stands for every coding not named.
  if (!brotli_named) brotli_q = any_q;
  if (!gzip_named) gzip_q = any_q;
  if (brotli_q > 0 && brotli_q >= gzip_q) return ContentCoding::brotli;
  if (gzip_q > 0) return ContentCoding::gzip;
  return ContentCoding::identity;
}

const char* coding_name(ContentCoding c) {
  switch (c) {
    case ContentCoding::brotli: return "br";
    case ContentCoding::gzip: return "gzip";
    case ContentCoding::identity: return "";
  }
  return "";
}

std::string compress(std::string_view body, ContentCoding coding) {
  if (coding == ContentCoding::brotli) return brotli(body);
  if (coding == ContentCoding::gzip) return gzip(body);
  return std::string(body);
}

std::shared_ptr<const std::string> CompressionCache::compressed(const std::string& body, ContentCoding coding,
                                                                bool fresh) {
  if (fresh) return std::make_shared<const std::string>(compress(body, coding));
  const std::string key = std::string(coding_name(coding)) + ":" + api::sha256_hex(body);
  if (auto found = cache_.find(key)) return found;
  auto out = std::make_shared<const std::string>(compress(body, coding));
  if (!out->empty()) cache_.insert(key, out, out->capacity() + 2 * key.capacity() + 192);
  return out;
}

}  // namespace milstol::server
