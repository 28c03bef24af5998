#include "response_encoding.hpp"

#include "milstol/api/hashing.hpp"
#include "text_lists.hpp"

namespace milstol::server {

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

std::shared_ptr<const std::string> CompressionCache::compressed(const std::string& body, ContentCoding coding,
                                                                bool solved_now) {
  if (solved_now) return std::make_shared<const std::string>(compressors_.compress(body, coding));
  const std::string key = std::string(coding_name(coding)) + ":" + api::sha256_hex(body);
  if (auto found = cache_.find(key)) return found;
  auto out = std::make_shared<const std::string>(compressors_.compress(body, coding));
  if (!out->empty()) cache_.insert(key, out, out->capacity() + 2 * key.capacity() + 192);
  return out;
}

}  // namespace milstol::server
