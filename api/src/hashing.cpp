#include "milstol/api/hashing.hpp"

#include <openssl/evp.h>

#include <array>
#include <stdexcept>

#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"

namespace milstol::api {

std::string sha256_hex(std::string_view data) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(data.data(), data.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

std::string canonical_json(const AircraftDefinition& definition) { return dump_text(to_json(definition)); }

std::string aircraft_id(const AircraftDefinition& definition) {
  return sha256_hex(canonical_json(definition)).substr(0, 32);
}

}  // namespace milstol::api
