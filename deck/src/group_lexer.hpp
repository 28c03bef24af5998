#pragma once
// The tokens of one namelist group's body, and the Fortran constants in them.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "cards.hpp"

namespace milstol::deck {

enum class TokenKind { name, number, equals, comma, star, open, close, end_of_group, end_of_deck };

struct Token {
  TokenKind kind = TokenKind::end_of_deck;
  std::string text;  // names in upper case, numbers as written
  int line = 0;
};

// The token as an error message names it.
std::string describe(const Token& token);

// The tokens of one group's body, from just after "$NAME" to its terminator
// ("$", "$END", "&END" or "/"), across lines. After the terminator the rest of
// its line must be blank; the group's reader then goes on at the next line.
class GroupLexer {
 public:
  GroupLexer(const DeckLines& lines, std::size_t line_index, std::size_t column, std::string_view group,
             int group_line)
      : lines_(lines), line_(line_index), column_(column), group_(group), group_line_(group_line) {}

  const Token& peek() {
    if (!ahead_) ahead_ = scan();
    return *ahead_;
  }

  Token take() {
    Token token = peek();
    ahead_.reset();
    return token;
  }

  // The line after the one that holds the terminator.
  std::size_t next_line_index() const { return line_ + 1; }

 private:
  std::string_view current() const { return lines_[line_]; }
  int line_number() const { return number_of(line_); }

  Token make(TokenKind kind, std::string text) const { return {kind, std::move(text), line_number()}; }

  bool skip_blanks();
  Token scan();
  Token sigil();
  Token terminator();
  Token word();

  const DeckLines& lines_;
  std::size_t line_;
  std::size_t column_;
  std::string_view group_;
  int group_line_;
  std::optional<Token> ahead_;
};

// A Fortran real or integer constant: 135000.  -4.  .40  1.E-3  1.5D0  +7
std::optional<double> fortran_number(std::string_view text);

}  // namespace milstol::deck
