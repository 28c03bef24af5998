#pragma once
// Lists in request text: a header's comma-separated items, a query's
// '&'-separated parameters.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace milstol::server {

// Header names, tokens and media types are ASCII: only A-Z change case.
inline char ascii_lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c | 0x20) : c; }

inline std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = ascii_lower(c);
  return out;
}

// Whether two names are the same but for ASCII case.
inline bool equal_without_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  return true;
}

// `s` without the spaces and tabs at its ends (RFC 9110's optional white
// space).
inline std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Calls `each` with every piece of `text` between two `separator`s, as it
// is (untrimmed; an empty piece too, but none after a final separator).
template <typename Each>
void for_each_piece(std::string_view text, char separator, Each&& each) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(separator, start);
    if (end == std::string_view::npos) end = text.size();
    each(text.substr(start, end - start));
    start = end + 1;
  }
}

// The items of an Accept-style header (RFC 9110 section 12.4.2), each
// lowercased and trimmed, with its q parameter (1 when it has none, 0 when
// it cannot be read); empty items are left out.
std::vector<std::pair<std::string, double>> weighted_items(std::string_view header);

}  // namespace milstol::server
