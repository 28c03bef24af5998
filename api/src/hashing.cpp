#include "milstol/api/hashing.hpp"

#include <openssl/evp.h>

#include <array>
#include <stdexcept>

#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"

namespace milstol::api {

namespace {

// The digest fetched from OpenSSL's provider once: EVP_sha256() is fetched
// again by every EVP_Digest, which cost several times the hash of a result's
// cache key. Never changed after it is made.
const EVP_MD* sha256() {
  static const EVP_MD* const md = EVP_MD_fetch(nullptr, "SHA256", nullptr);
  if (!md) throw std::runtime_error("SHA-256 is not available");
  return md;
}

}  // namespace

std::string sha256_hex(std::string_view data) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(data.data(), data.size(), digest.data(), &length, sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  static constexpr char hex[] = "0123456789abcdef";
  std::array<char, 2 * EVP_MAX_MD_SIZE> text{};
  for (unsigned int i = 0; i < length; ++i) {
    text[2 * i] = hex[digest[i] >> 4];
    text[2 * i + 1] = hex[digest[i] & 15];
  }
  return std::string(text.data(), 2 * length);
}

std::string canonical_json(const AircraftDefinition& definition) { return dump_text(to_json(definition)); }

std::string aircraft_id(const AircraftDefinition& definition) {
  return sha256_hex(canonical_json(definition)).substr(0, 32);
}

}  // namespace milstol::api
