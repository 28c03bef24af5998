#include "milstol/api/indented_json.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

namespace milstol::api {
namespace {

// The text written into a buffer of fixed size through a pointer (no size
// kept up to date for each character), handed on whenever the next token
// might not fit.
class PieceBuffer {
 public:
  PieceBuffer(size_t piece_bytes, const std::function<void(std::string_view)>& write)
      : buffer_(piece_bytes, '\0'), at_(buffer_.data()), write_(write) {}

  // Room for `bytes` more at `at()`.
  char* room(size_t bytes) {
    if (static_cast<size_t>(buffer_.data() + buffer_.size() - at_) < bytes) {
      flush();
      if (buffer_.size() < bytes) {
        buffer_.resize(bytes);
        at_ = buffer_.data();
      }
    }
    return at_;
  }
  void advance_to(char* p) { at_ = p; }
  void flush() {
    if (at_ != buffer_.data()) write_(std::string_view(buffer_.data(), static_cast<size_t>(at_ - buffer_.data())));
    at_ = buffer_.data();
  }

 private:
  std::string buffer_;
  char* at_;
  const std::function<void(std::string_view)>& write_;
};

// The bytes of an 8-byte word equal to `byte`: the high bit of each set (a
// byte after the first one found may be set wrongly; the first is exact).
uint64_t bytes_equal(uint64_t word, unsigned char byte) {
  constexpr uint64_t ones = 0x0101010101010101u, highs = 0x8080808080808080u;
  const uint64_t x = word ^ (ones * byte);
  return (x - ones) & ~x & highs;
}

// The offset of the first byte of text[from, ...) that `found` marks in its
// word (eight at a time while eight are left), or the text's size.
template <typename Found>
size_t find_first(std::string_view text, size_t from, Found&& found) {
  for (; from + 8 <= text.size(); from += 8) {
    // The text's first byte made the word's lowest, whatever the machine's
    // byte order (a borrow only runs toward later bytes).
    uint64_t word;
    std::memcpy(&word, text.data() + from, 8);
    if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
    if (const uint64_t marks = found(word)) return from + static_cast<size_t>(std::countr_zero(marks)) / 8;
  }
  for (; from < text.size(); ++from) {
    uint64_t word = static_cast<unsigned char>(text[from]);
    if (found(word) & 0x80u) return from;
  }
  return text.size();
}

// The length of the token at text[i] that is written as it is: a string
// with its quotes (a backslash escapes the next character; the rest of the
// text when it is not closed), or a number or literal up to the next
// structural character.
size_t verbatim_length(std::string_view text, size_t i) {
  if (text[i] == '"') {
    for (size_t from = i + 1;;) {
      const size_t at = find_first(text, from, [](uint64_t w) { return bytes_equal(w, '"') | bytes_equal(w, '\\'); });
      if (at >= text.size()) return text.size() - i;
      if (text[at] == '"') return at + 1 - i;
      from = at + 2;  // past the escaped character
      if (from >= text.size()) return text.size() - i;
    }
  }
  const size_t end = find_first(text, i + 1, [](uint64_t w) {
    return bytes_equal(w, ',') | bytes_equal(w, '}') | bytes_equal(w, ']');
  });
  return end - i;
}

}  // namespace

void write_indented_json(std::string_view compact, const std::function<void(std::string_view)>& write,
                         size_t piece_bytes) {
  PieceBuffer out(std::max<size_t>(piece_bytes, 1), write);
  size_t depth = 0;
  // A character, then a new line and the indent of `depth`.
  const auto then_new_line = [&](char c) {
    char* p = out.room(2 + 2 * depth);
    *p++ = c;
    *p++ = '\n';
    std::memset(p, ' ', 2 * depth);
    out.advance_to(p + 2 * depth);
  };
  for (size_t i = 0; i < compact.size(); ++i) {
    const char c = compact[i];
    switch (c) {
      case '{':
      case '[':
        if (i + 1 < compact.size() && (compact[i + 1] == '}' || compact[i + 1] == ']')) {
          char* p = out.room(2);  // an empty object or array stays on its line
          p[0] = c;
          p[1] = compact[++i];
          out.advance_to(p + 2);
        } else {
          ++depth;
          then_new_line(c);
        }
        break;
      case '}':
      case ']': {
        --depth;
        char* p = out.room(2 + 2 * depth);
        *p++ = '\n';
        std::memset(p, ' ', 2 * depth);
        p[2 * depth] = c;
        out.advance_to(p + 2 * depth + 1);
        break;
      }
      case ',':
        then_new_line(c);
        break;
      case ':': {
        char* p = out.room(2);
        p[0] = ':';
        p[1] = ' ';
        out.advance_to(p + 2);
        break;
      }
      default: {
        const size_t length = verbatim_length(compact, i);
        char* p = out.room(length);
        std::memcpy(p, compact.data() + i, length);
        out.advance_to(p + length);
        i += length - 1;
      }
    }
  }
  out.flush();
}

std::string indented_json(std::string_view compact) {
  std::string out;
  out.reserve(compact.size() * 2);
  write_indented_json(compact, [&out](std::string_view piece) { out += piece; });
  return out;
}

}  // namespace milstol::api
