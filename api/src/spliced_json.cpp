#include "spliced_json.hpp"

#include <stdexcept>

#include "milstol/api/text.hpp"

namespace milstol::api {

SplicedObject::SplicedObject(const nlohmann::json& head) {
  if (!head.is_object()) throw std::logic_error("SplicedObject: the head is not a JSON object");
  text_ = dump_text(head);
  text_.pop_back();  // its closing brace, written again by finish()
  empty_ = head.empty();
}

void SplicedObject::separate() {
  if (!empty_) text_ += ',';
  empty_ = false;
}

SplicedObject& SplicedObject::add(std::string_view key, std::string_view raw_value) {
  separate();
  text_ += dump_text(nlohmann::json(std::string(key)));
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

}  // namespace milstol::api
