#pragma once
// JSON object text made of a head object and members whose values are
// already JSON text: a cached result goes into a response as it is, without
// being parsed and written again.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace milstol::api {

class SplicedObject {
 public:
  // The head's members come first, written as dump_text() writes them.
  explicit SplicedObject(const nlohmann::json& head);

  // Appends "key": raw_value, where raw_value is JSON text.
  SplicedObject& add(std::string_view key, std::string_view raw_value);
  // Appends the members of raw_object, the text of a JSON object.
  SplicedObject& add_members_of(std::string_view raw_object);

  // The object's text, closing brace included (moved out: call it last).
  std::string finish();

 private:
  void separate();

  std::string text_;  // "{" and the members so far
  bool empty_;
};

}  // namespace milstol::api
