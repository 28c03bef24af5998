#include "group_lexer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

#include "milstol/deck/deck_reader.hpp"

namespace milstol::deck {

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::name:
    case TokenKind::number: return token.text;
    case TokenKind::end_of_group: return "the end of the namelist";
    case TokenKind::end_of_deck: return "the end of the deck";
    default: return "'" + token.text + "'";
  }
}

// Moves to the next character that is not blank; false at the end of the deck.
bool GroupLexer::skip_blanks() {
  while (line_ < lines_.size()) {
    while (column_ < current().size() && is_blank(current()[column_])) ++column_;
    if (column_ < current().size()) return true;
    if (line_ + 1 == lines_.size()) return false;
    ++line_;
    column_ = 0;
  }
  return false;
}

Token GroupLexer::scan() {
  if (!skip_blanks()) return make(TokenKind::end_of_deck, "");
  const char c = current()[column_];
  switch (c) {
    case '=': ++column_; return make(TokenKind::equals, "=");
    case ',': ++column_; return make(TokenKind::comma, ",");
    case '*': ++column_; return make(TokenKind::star, "*");
    case '(': ++column_; return make(TokenKind::open, "(");
    case ')': ++column_; return make(TokenKind::close, ")");
    case '/': ++column_; return terminator();
    case '$':
    case '&': return sigil();
    default: break;
  }
  if (is_word_char(c)) return word();
  throw DeckError(line_number(), "unexpected character '" + std::string(1, c) + "' in namelist " +
                                     std::string(group_));
}

// "$" or "$END" or "&END" ends the group; "$NAME" or "&NAME" starts another.
Token GroupLexer::sigil() {
  const char c = current()[column_];
  std::size_t end = column_ + 1;
  if (end < current().size() && is_letter(current()[end]))
    while (end < current().size() && is_name_char(current()[end])) ++end;
  const std::string name = upper(current().substr(column_ + 1, end - column_ - 1));
  if (name == "END" || (c == '$' && name.empty())) {
    column_ = end;
    return terminator();
  }
  if (name.empty())
    throw DeckError(line_number(), "unexpected character '&' in namelist " + std::string(group_));
  throw DeckError(line_number(), "namelist " + std::string(group_) + " from line " + std::to_string(group_line_) +
                                     " is not terminated before " + std::string(1, c) + name);
}

Token GroupLexer::terminator() {
  if (!trim(current().substr(column_)).empty())
    throw DeckError(line_number(), "text after the end of namelist " + std::string(group_));
  column_ = current().size();
  return make(TokenKind::end_of_group, "$");
}

Token GroupLexer::word() {
  const std::size_t start = column_;
  while (column_ < current().size() && is_word_char(current()[column_])) ++column_;
  const std::string_view text = current().substr(start, column_ - start);
  if (!is_letter(text.front())) return make(TokenKind::number, std::string(text));
  if (!std::all_of(text.begin(), text.end(), is_name_char))
    throw DeckError(line_number(), "bad variable name " + std::string(text) + " in namelist " + std::string(group_));
  return make(TokenKind::name, upper(text));
}

std::optional<double> fortran_number(std::string_view text) {
  std::size_t i = 0;
  const auto digits = [&] {
    std::size_t count = 0;
    while (i < text.size() && is_digit(text[i])) ++i, ++count;
    return count;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return std::nullopt;
  if (i < text.size() && std::string_view("EeDd").find(text[i]) != std::string_view::npos) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return std::nullopt;
  }
  if (i != text.size()) return std::nullopt;

  std::string c(text.front() == '+' ? text.substr(1) : text);
  std::replace_if(c.begin(), c.end(), [](char ch) { return ch == 'D' || ch == 'd'; }, 'e');
  double value = 0.0;
  const auto [end, error] = std::from_chars(c.data(), c.data() + c.size(), value);
  if (error != std::errc() || end != c.data() + c.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace milstol::deck
