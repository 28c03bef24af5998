#include "text_lists.hpp"

#include <cstdlib>

namespace milstol::server {
std::vector<std::pair<std::string, double>> weighted_items(std::string_view header) {
  std::vector<std::pair<std::string, double>> out;
  for_each_piece(header, ',', [&](std::string_view item) {
    const size_t semicolon = item.find(';');
    std::string name = ascii_lower(trim_blanks(item.substr(0, semicolon)));
    if (name.empty()) return;
    double q = 1.0;
    if (semicolon != std::string_view::npos)
      for_each_piece(item.substr(semicolon + 1), ';', [&](std::string_view parameter) {
        const std::string p = ascii_lower(trim_blanks(parameter));
        if (p.rfind("q=", 0) != 0) return;
        char* end = nullptr;
        q = std::strtod(p.c_str() + 2, &end);
        if (end == p.c_str() + 2 || *end != '\0' || !(q >= 0)) q = 0.0;  // an unreadable weight: not acceptable
      });
    out.emplace_back(std::move(name), q);
  });
  return out;
}

}  // namespace milstol::server
