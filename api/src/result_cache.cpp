#include "result_cache.hpp"

#include "milstol/api/hashing.hpp"

namespace milstol::api {

std::string result_key(const char* phase, const std::string& aircraft, const std::string& inputs,
                       const std::string& rules, const std::string& options) {
  return sha256_hex(std::string(phase) + "\n" + aircraft + "\n" + inputs + "\n" + rules + "\n" + options);
}

}  // namespace milstol::api
