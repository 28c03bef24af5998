#pragma once
// Decoders for the tests of compressed answers: zlib's and brotli's own, so
// that what the server's coders write is read by other code than theirs.
#include <string>

namespace milstol::testing_support {

// The bytes of one whole gzip (or brotli) stream; "<not gzip>" ("<not
// brotli>") when `coded` is not one whole stream with nothing after it.
std::string gunzip(const std::string& coded);
std::string unbrotli(const std::string& coded);

}  // namespace milstol::testing_support
