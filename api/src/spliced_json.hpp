#pragma once
// JSON object text made of a head object and members whose values are
// already JSON text: a cached result goes into a response as it is, without
// being parsed and written again.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace milstol::api {

class SplicedObject {
 public:
  // The head's members come first, written as dump_text() writes them.
  explicit SplicedObject(const nlohmann::json& head);
  // The head given as the text of a JSON object (what dump_text() wrote).
  static SplicedObject of_text(std::string_view head_text);

  // Appends "key": raw_value, where raw_value is JSON text.
  SplicedObject& add(std::string_view key, std::string_view raw_value);
  // Appends the members of raw_object, the text of a JSON object.
  SplicedObject& add_members_of(std::string_view raw_object);

  // The object's text, closing brace included (moved out: call it last).
  std::string finish();

 private:
  SplicedObject() = default;
  void separate();

  std::string text_;  // "{" and the members so far
  bool empty_;
};

// JSON object text with its members in key order, as dump_text() writes a
// json object, some of them JSON text already: the same bytes as parsing
// the raw values into the object and writing it whole. The text given to
// add_members_of() and add() is not copied: it must live until finish().
class KeyOrderedObject {
 public:
  // Each member of `object` (a JSON object), its value written by dump_text().
  KeyOrderedObject& add_members(const nlohmann::json& object);
  // The members of the text of a JSON object, as dump_text() wrote it.
  KeyOrderedObject& add_members_of(std::string_view object_text);
  // "key": raw_value, where raw_value is JSON text. Keys are unique.
  KeyOrderedObject& add(std::string_view key, std::string_view raw_value);

  std::string finish();

 private:
  std::vector<std::pair<std::string, std::string_view>> members_;  // key, value text
  std::vector<std::unique_ptr<std::string>> written_;  // the values add_members() wrote
};

}  // namespace milstol::api
