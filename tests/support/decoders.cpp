#include "decoders.hpp"

#include <brotli/decode.h>
#include <zlib.h>

#include <cstdint>

namespace milstol::testing_support {

std::string gunzip(const std::string& coded) {
  z_stream s{};
  if (inflateInit2(&s, 15 + 16) != Z_OK) return "<not gzip>";
  std::string out;
  char buffer[1 << 14];
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(coded.data()));
  s.avail_in = static_cast<uInt>(coded.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    s.next_out = reinterpret_cast<Bytef*>(buffer);
    s.avail_out = sizeof buffer;
    rc = inflate(&s, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - s.avail_out);
  }
  const bool whole = rc == Z_STREAM_END && s.avail_in == 0;
  inflateEnd(&s);
  return whole ? out : "<not gzip>";
}

std::string unbrotli(const std::string& coded) {
  BrotliDecoderState* s = BrotliDecoderCreateInstance(nullptr, nullptr, nullptr);
  if (!s) return "<not brotli>";
  std::string out;
  size_t available_in = coded.size();
  const auto* next_in = reinterpret_cast<const uint8_t*>(coded.data());
  BrotliDecoderResult rc = BROTLI_DECODER_RESULT_NEEDS_MORE_OUTPUT;
  while (rc == BROTLI_DECODER_RESULT_NEEDS_MORE_OUTPUT) {
    uint8_t buffer[1 << 14];
    size_t available_out = sizeof buffer;
    uint8_t* next_out = buffer;
    rc = BrotliDecoderDecompressStream(s, &available_in, &next_in, &available_out, &next_out, nullptr);
    out.append(reinterpret_cast<char*>(buffer), sizeof buffer - available_out);
  }
  BrotliDecoderDestroyInstance(s);
  return rc == BROTLI_DECODER_RESULT_SUCCESS && available_in == 0 ? out : "<not brotli>";
}

}  // namespace milstol::testing_support
