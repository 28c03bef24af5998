#pragma once
// The deck as card text: its lines, blanks and comments, columns of a card,
// and where a namelist starts.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace milstol::deck {

bool is_blank(char c);
bool is_letter(char c);
bool is_digit(char c);
bool is_name_char(char c);
bool is_word_char(char c);

std::string upper(std::string_view text);
std::string_view trim(std::string_view text);

// Columns first..last (1-based, inclusive) of a card, as far as it reaches.
std::string_view columns(std::string_view card, std::size_t first, std::size_t last);

// The deck split into lines ("\n" or "\r\n"); a final newline ends the last
// line rather than starting an empty one.
class DeckLines {
 public:
  explicit DeckLines(std::string_view text);

  std::size_t size() const { return lines_.size(); }
  std::string_view operator[](std::size_t index) const { return lines_[index]; }
  // The line to name when the deck ends too early: its last one.
  int last_number() const;

 private:
  std::vector<std::string_view> lines_;
};

// The 1-based line number of a 0-based line index.
int number_of(std::size_t line_index);

// The line number of a byte offset into the text.
int line_at(std::string_view text, std::size_t offset);

bool is_comment_or_blank(std::string_view line);

// "$NAME" or "&NAME" at the start of a line (after blanks): where the name is.
struct GroupStart {
  std::string name;        // upper case
  std::size_t end_column;  // just past the name
};

std::optional<GroupStart> group_start(std::string_view line);

}  // namespace milstol::deck
