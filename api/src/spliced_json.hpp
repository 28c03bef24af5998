#pragma once
// JSON object text made of a head object and members whose values are
// already JSON text: a cached result goes into a response as it is, without
// being parsed and written again.
#include <functional>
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
// the raw values into the object and writing it whole. The keys and text
// given to add_members_of(), add() and add_written() are not copied: they
// must live until the object is finished.
class KeyOrderedObject {
 public:
  KeyOrderedObject() { members_.reserve(8); }

  // Each member of `object` (a JSON object), its value written by dump_text().
  KeyOrderedObject& add_members(const nlohmann::json& object);
  // The members of the text of a JSON object, as dump_text() wrote it.
  KeyOrderedObject& add_members_of(std::string_view object_text);
  // "key": raw_value, where raw_value is JSON text. Keys are unique.
  KeyOrderedObject& add(std::string_view key, std::string_view raw_value);
  // "key": the JSON text `write` appends to the object's text at the
  // member's place (a large value written where it goes instead of being
  // made apart and copied in).
  KeyOrderedObject& add_written(std::string_view key, std::function<void(std::string&)> write);

  // The object's text appended to `out`.
  void finish_into(std::string& out);
  std::string finish();

 private:
  struct Member {
    std::string_view key, text;
    std::function<void(std::string&)> write;  // when set, writes the value in place of `text`
  };
  std::vector<Member> members_;
  std::vector<std::unique_ptr<std::string>> owned_;  // what add_members() wrote, the keys unescaped
};

}  // namespace milstol::api
