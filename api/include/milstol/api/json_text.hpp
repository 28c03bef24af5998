#pragma once
// JSON text written straight from values, byte for byte as dump_text() writes
// the same document: numbers as nlohmann writes them (a non-finite one as
// null), strings escaped as it escapes them, and every object's keys given in
// key order (checked: a key out of order throws std::logic_error). What the
// results are written with, without building a json document first.
#include <string>
#include <string_view>
#include <vector>

namespace milstol::api {

// `text` as a JSON string, as dump_text() writes it, appended to `out`.
void append_json_string(std::string& out, std::string_view text);

class JsonText {
 public:
  // `expected_bytes`: room made at once for the text (a result's is 2-4 KB).
  explicit JsonText(size_t expected_bytes = 4096) { out_.reserve(expected_bytes); }

  JsonText& begin_object();
  JsonText& end_object();
  JsonText& begin_array();
  JsonText& end_array();
  // The next member's key; it must sort after the object's previous key, and
  // its text must live until the object ends (a literal, as a rule).
  JsonText& key(std::string_view name);

  JsonText& value(double v);
  JsonText& value(int v);
  JsonText& value(bool v);
  JsonText& value(std::string_view text);
  JsonText& value(const char* text) { return value(std::string_view(text)); }
  // A value that is JSON text already (what dump_text() wrote).
  JsonText& raw(std::string_view json_text);

  // key(name) then value(v).
  template <typename T>
  JsonText& member(std::string_view name, const T& v) {
    return key(name).value(v);
  }

  // The text (moved out: call it last).
  std::string finish();

 private:
  void before_value();

  struct Level {
    bool object;
    bool empty = true;
    std::string_view last_key;
  };
  std::string out_;
  std::vector<Level> levels_;
  bool after_key_ = false;
};

}  // namespace milstol::api
