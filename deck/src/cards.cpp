#include "cards.hpp"

#include <algorithm>
#include <cctype>

namespace milstol::deck {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_name_char(char c) { return is_letter(c) || is_digit(c); }
bool is_word_char(char c) { return is_name_char(c) || c == '.' || c == '+' || c == '-'; }

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

std::string_view columns(std::string_view card, std::size_t first, std::size_t last) {
  if (card.size() < first) return {};
  return card.substr(first - 1, last - first + 1);
}

DeckLines::DeckLines(std::string_view text) {
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines_.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

int DeckLines::last_number() const { return std::max<int>(1, static_cast<int>(lines_.size())); }

int number_of(std::size_t line_index) { return static_cast<int>(line_index) + 1; }

int line_at(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

bool is_comment_or_blank(std::string_view line) {
  const std::string_view text = trim(line);
  if (text.empty() || text.front() == '*' || text.front() == '!') return true;
  const bool fortran_comment = (line[0] == 'C' || line[0] == 'c') && (line.size() == 1 || is_blank(line[1]));
  return fortran_comment;
}

std::optional<GroupStart> group_start(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && is_blank(line[i])) ++i;
  if (i + 1 >= line.size() || (line[i] != '$' && line[i] != '&') || !is_letter(line[i + 1])) return std::nullopt;
  const std::size_t first = ++i;
  while (i < line.size() && is_name_char(line[i])) ++i;
  return GroupStart{upper(line.substr(first, i - first)), i};
}

}  // namespace milstol::deck
