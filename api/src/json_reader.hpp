#pragma once
// Reads one JSON object field by field, naming every offending field by its
// JSON pointer, and refuses the fields it was not asked for.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "milstol/api/problem.hpp"

namespace milstol::api {

std::string pointer_token(const std::string& key);  // RFC 6901 escaping

class ObjectReader {
 public:
  ObjectReader(const nlohmann::json& j, std::string pointer);

  // Whether the field is given: null means absent (and is not an unknown field).
  bool has(const char* key);
  std::string pointer_of(const char* key) const { return pointer_ + "/" + pointer_token(key); }
  const nlohmann::json& raw(const char* key);

  double number(const char* key, double fallback);
  double required_number(const char* key);
  std::vector<double> numbers(const char* key, bool required, size_t max_size);
  // `max_length` counts characters (code points), not bytes.
  std::string string(const char* key, const std::string& fallback, size_t max_length);
  bool boolean(const char* key, bool fallback);
  // Throws for any field not read.
  void finish() const;

 private:
  double as_number(const nlohmann::json& v, const std::string& pointer) const;
  const nlohmann::json& object_;
  std::string pointer_;
  std::set<std::string> read_;
};

}  // namespace milstol::api
