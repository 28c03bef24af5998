#include "result_cache.hpp"

#include <string_view>

#include "milstol/api/hashing.hpp"

namespace milstol::api {

std::string result_key(const char* phase, const std::string& aircraft, const std::string& inputs,
                       const std::string& rules, const std::string& options) {
  std::string text;
  text.reserve(std::char_traits<char>::length(phase) + aircraft.size() + inputs.size() + rules.size() +
               options.size() + 4);
  for (std::string_view part : {std::string_view(phase), std::string_view(aircraft), std::string_view(inputs),
                                std::string_view(rules)}) {
    text += part;
    text += '\n';
  }
  text += options;
  return sha256_hex(text);
}

}  // namespace milstol::api
