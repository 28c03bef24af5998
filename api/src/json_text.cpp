#include "milstol/api/json_text.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "milstol/api/text.hpp"

namespace milstol::api {
namespace {

// Printable ASCII without a quote or a backslash: written as it is. Every
// byte is looked at, without a branch each, so that the loop is vectorized
// (most keys and messages are plain; a bool flag would keep it scalar).
bool plain(std::string_view text) {
  unsigned char special = 0;
  for (unsigned char c : text) special |= (c < 0x20) | (c >= 0x7F) | (c == '"') | (c == '\\');
  return !special;
}

}  // namespace

void append_json_string(std::string& out, std::string_view text) {
  if (plain(text)) {
    out += '"';
    out += text;
    out += '"';
  } else {
    out += dump_text(nlohmann::json(std::string(text)));  // escapes, and U+FFFD for bad UTF-8
  }
}

void JsonText::before_value() {
  if (levels_.empty()) {
    if (!out_.empty()) throw std::logic_error("JsonText: a second top-level value");
    return;
  }
  Level& level = levels_.back();
  if (level.object) {
    if (!after_key_) throw std::logic_error("JsonText: a member without a key");
    after_key_ = false;
    return;
  }
  if (!level.empty) out_ += ',';
  level.empty = false;
}

JsonText& JsonText::begin_object() {
  before_value();
  out_ += '{';
  levels_.push_back({true, true, {}});
  return *this;
}

JsonText& JsonText::end_object() {
  if (levels_.empty() || !levels_.back().object || after_key_)
    throw std::logic_error("JsonText: end_object out of place");
  levels_.pop_back();
  out_ += '}';
  return *this;
}

JsonText& JsonText::begin_array() {
  before_value();
  out_ += '[';
  levels_.push_back({false, true, {}});
  return *this;
}

JsonText& JsonText::end_array() {
  if (levels_.empty() || levels_.back().object) throw std::logic_error("JsonText: end_array out of place");
  levels_.pop_back();
  out_ += ']';
  return *this;
}

JsonText& JsonText::key(std::string_view name) {
  if (levels_.empty() || !levels_.back().object || after_key_) throw std::logic_error("JsonText: a key out of place");
  Level& level = levels_.back();
  if (!level.empty && !(level.last_key < name))
    throw std::logic_error("JsonText: key \"" + std::string(name) + "\" after \"" + std::string(level.last_key) +
                           "\" is out of key order");
  if (!level.empty) out_ += ',';
  level.empty = false;
  level.last_key = name;
  append_json_string(out_, name);
  out_ += ':';
  after_key_ = true;
  return *this;
}

JsonText& JsonText::value(double v) {
  before_value();
  if (!std::isfinite(v)) {
    out_ += "null";
    return *this;
  }
  // nlohmann's own shortest round-trip form (grisu2, with ".0" on a whole
  // number), the one its serializer writes.
  char buffer[64];
  char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, v);
  out_.append(buffer, end);
  return *this;
}

JsonText& JsonText::value(int v) {
  before_value();
  char buffer[16];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out_.append(buffer, end);
  return *this;
}

JsonText& JsonText::value(bool v) {
  before_value();
  out_ += v ? "true" : "false";
  return *this;
}

JsonText& JsonText::value(std::string_view text) {
  before_value();
  append_json_string(out_, text);
  return *this;
}

JsonText& JsonText::raw(std::string_view json_text) {
  before_value();
  out_ += json_text;
  return *this;
}

std::string JsonText::finish() {
  if (!levels_.empty() || after_key_) throw std::logic_error("JsonText: finished inside an object or array");
  return std::move(out_);
}

}  // namespace milstol::api
