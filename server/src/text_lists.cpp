#include "text_lists.hpp"

#include <cstdlib>

namespace milstol::server {
namespace {

std::string lower_trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c | 0x20);
  return out;
}

}  // namespace

std::vector<std::pair<std::string, double>> weighted_items(std::string_view header) {
  std::vector<std::pair<std::string, double>> out;
  for_each_piece(header, ',', [&](std::string_view item) {
    const size_t semicolon = item.find(';');
    std::string name = lower_trimmed(item.substr(0, semicolon));
    if (name.empty()) return;
    double q = 1.0;
    if (semicolon != std::string_view::npos)
      for_each_piece(item.substr(semicolon + 1), ';', [&](std::string_view parameter) {
        const std::string p = lower_trimmed(parameter);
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
