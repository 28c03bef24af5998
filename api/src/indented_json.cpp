#include "milstol/api/indented_json.hpp"

namespace milstol::api {
namespace {

// Appends the indented text to `out`, calling `after_token()` after each
// token (where a caller may hand `out` on and empty it).
template <typename AfterToken>
void indent(std::string_view compact, std::string& out, AfterToken&& after_token) {
  size_t depth = 0;
  const auto new_line = [&] {
    out += '\n';
    out.append(2 * depth, ' ');
  };
  for (size_t i = 0; i < compact.size(); ++i) {
    const char c = compact[i];
    switch (c) {
      case '"': {
        // A string as it is, up to its closing quote (a backslash escapes the
        // next character).
        size_t end = i + 1;
        while (end < compact.size() && compact[end] != '"') end += compact[end] == '\\' ? 2 : 1;
        if (end >= compact.size()) end = compact.size() - 1;
        out.append(compact.substr(i, end - i + 1));
        i = end;
        break;
      }
      case '{':
      case '[':
        out += c;
        if (i + 1 < compact.size() && (compact[i + 1] == '}' || compact[i + 1] == ']')) {
          out += compact[++i];  // an empty object or array stays on its line
        } else {
          ++depth;
          new_line();
        }
        break;
      case '}':
      case ']':
        --depth;
        new_line();
        out += c;
        break;
      case ',':
        out += c;
        new_line();
        break;
      case ':':
        out += ": ";
        break;
      default: {
        // A number or a literal: up to the next structural character.
        size_t end = i + 1;
        while (end < compact.size() && compact[end] != ',' && compact[end] != '}' && compact[end] != ']') ++end;
        out.append(compact.substr(i, end - i));
        i = end - 1;
      }
    }
    after_token();
  }
}

}  // namespace

std::string indented_json(std::string_view compact) {
  std::string out;
  out.reserve(compact.size() * 2);
  indent(compact, out, [] {});
  return out;
}

void write_indented_json(std::string_view compact, const std::function<void(std::string_view)>& write,
                         size_t piece_bytes) {
  std::string piece;
  piece.reserve(piece_bytes + 256);
  indent(compact, piece, [&] {
    if (piece.size() < piece_bytes) return;
    write(piece);
    piece.clear();
  });
  if (!piece.empty()) write(piece);
}

}  // namespace milstol::api
