#include "spliced_json.hpp"

#include <algorithm>
#include <stdexcept>

#include "milstol/api/json_text.hpp"
#include "milstol/api/text.hpp"

namespace milstol::api {

SplicedObject::SplicedObject(const nlohmann::json& head) {
  if (!head.is_object()) throw std::logic_error("SplicedObject: the head is not a JSON object");
  text_ = dump_text(head);
  text_.pop_back();  // its closing brace, written again by finish()
  empty_ = head.empty();
}

SplicedObject SplicedObject::of_text(std::string_view head_text) {
  if (head_text.size() < 2 || head_text.front() != '{' || head_text.back() != '}')
    throw std::logic_error("SplicedObject: the head is not a JSON object's text");
  SplicedObject o;
  o.text_ = head_text.substr(0, head_text.size() - 1);
  o.empty_ = head_text.size() == 2;
  return o;
}

void SplicedObject::separate() {
  if (!empty_) text_ += ',';
  empty_ = false;
}

SplicedObject& SplicedObject::add(std::string_view key, std::string_view raw_value) {
  separate();
  append_json_string(text_, key);
  text_ += ':';
  text_ += raw_value;
  return *this;
}

SplicedObject& SplicedObject::add_members_of(std::string_view raw_object) {
  if (raw_object.size() < 2 || raw_object.front() != '{' || raw_object.back() != '}')
    throw std::logic_error("SplicedObject: the members to add are not a JSON object's text");
  const std::string_view members = raw_object.substr(1, raw_object.size() - 2);
  if (members.find_first_not_of(" \t\r\n") == std::string_view::npos) return *this;
  separate();
  text_ += members;
  return *this;
}

std::string SplicedObject::finish() {
  text_ += '}';
  return std::move(text_);
}

KeyOrderedObject& KeyOrderedObject::add_members(const nlohmann::json& object) {
  if (!object.is_object()) throw std::logic_error("KeyOrderedObject: the members to add are not a JSON object");
  for (const auto& [key, value] : object.items()) {
    const std::string& owned_key = *owned_.emplace_back(std::make_unique<std::string>(key));
    members_.push_back({owned_key, *owned_.emplace_back(std::make_unique<std::string>(dump_text(value))), {}});
  }
  return *this;
}

namespace {

// The end of the JSON string that starts at text[i] (its opening quote): the
// offset of its closing quote.
size_t string_end(std::string_view text, size_t i) {
  for (++i; i < text.size() && text[i] != '"'; ++i)
    if (text[i] == '\\') ++i;
  if (i >= text.size()) throw std::logic_error("KeyOrderedObject: a string without its closing quote");
  return i;
}

// The end of the value that starts at text[i]: the offset of the ',' or '}'
// after it at the object's own depth.
size_t value_end(std::string_view text, size_t i) {
  int depth = 0;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') i = string_end(text, i);
    else if (c == '{' || c == '[') ++depth;
    else if (c == '}' || c == ']') {
      if (depth == 0) return i;
      --depth;
    } else if (c == ',' && depth == 0) {
      return i;
    }
  }
  throw std::logic_error("KeyOrderedObject: an object's text without its closing brace");
}

}  // namespace

KeyOrderedObject& KeyOrderedObject::add_members_of(std::string_view text) {
  if (text.size() < 2 || text.front() != '{' || text.back() != '}')
    throw std::logic_error("KeyOrderedObject: the members to add are not a JSON object's text");
  for (size_t i = 1; i + 1 < text.size();) {
    if (text[i] != '"') throw std::logic_error("KeyOrderedObject: a member without a key");
    const size_t key_end = string_end(text, i);
    if (key_end + 1 >= text.size() || text[key_end + 1] != ':')
      throw std::logic_error("KeyOrderedObject: a key without its colon");
    const std::string_view quoted = text.substr(i, key_end - i + 1);
    std::string_view key = quoted.substr(1, quoted.size() - 2);
    if (key.find('\\') != std::string_view::npos)
      key = *owned_.emplace_back(std::make_unique<std::string>(nlohmann::json::parse(quoted).get<std::string>()));
    const size_t end = value_end(text, key_end + 2);
    members_.push_back({key, text.substr(key_end + 2, end - key_end - 2), {}});
    i = end + 1;
  }
  return *this;
}

KeyOrderedObject& KeyOrderedObject::add(std::string_view key, std::string_view raw_value) {
  members_.push_back({key, raw_value, {}});
  return *this;
}

KeyOrderedObject& KeyOrderedObject::add_written(std::string_view key, std::function<void(std::string&)> write) {
  members_.push_back({key, {}, std::move(write)});
  return *this;
}

void KeyOrderedObject::finish_into(std::string& out) {
  std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) { return a.key < b.key; });
  out += '{';
  for (size_t i = 0; i < members_.size(); ++i) {
    if (i > 0) out += ',';
    append_json_string(out, members_[i].key);
    out += ':';
    if (members_[i].write) members_[i].write(out);
    else out += members_[i].text;
  }
  out += '}';
}

std::string KeyOrderedObject::finish() {
  size_t size = 2;
  for (const Member& m : members_) size += m.key.size() + m.text.size() + 4;
  std::string out;
  out.reserve(size);
  finish_into(out);
  return out;
}

}  // namespace milstol::api
