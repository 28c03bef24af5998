#include "json_reader.hpp"

#include <cmath>

#include "milstol/api/text.hpp"

namespace milstol::api {

Problem invalid_field(const std::string& pointer, const std::string& rule) {
  return Problem(422, "invalid-field", "A field breaks a rule", (pointer.empty() ? "/" : pointer) + ": " + rule,
                 pointer);
}

namespace {

Problem wrong_type(const std::string& pointer, const char* expected) {
  return Problem(422, "wrong-type", "A field has the wrong JSON type",
                 (pointer.empty() ? "/" : pointer) + ": must be " + expected, pointer);
}

}  // namespace

std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

ObjectReader::ObjectReader(const nlohmann::json& j, std::string pointer) : object_(j), pointer_(std::move(pointer)) {
  if (!j.is_object()) throw wrong_type(pointer_, "an object");
}

bool ObjectReader::has(const char* key) {
  const auto it = object_.find(key);
  if (it == object_.end()) return false;
  if (it->is_null()) {
    read_.insert(key);
    return false;
  }
  return true;
}

const nlohmann::json& ObjectReader::raw(const char* key) {
  read_.insert(key);
  return object_.at(key);
}

double ObjectReader::as_number(const nlohmann::json& v, const std::string& pointer) const {
  if (!v.is_number()) throw wrong_type(pointer, "a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw invalid_field(pointer, "must be a finite number");
  return d;
}

double ObjectReader::number(const char* key, double fallback) {
  read_.insert(key);
  const auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return fallback;
  return as_number(*it, pointer_of(key));
}

double ObjectReader::required_number(const char* key) {
  read_.insert(key);
  const auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) throw invalid_field(pointer_of(key), "is required");
  return as_number(*it, pointer_of(key));
}

std::vector<double> ObjectReader::numbers(const char* key, bool required, size_t max_size) {
  read_.insert(key);
  const auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) {
    if (required) throw invalid_field(pointer_of(key), "is required");
    return {};
  }
  const std::string p = pointer_of(key);
  if (!it->is_array()) throw wrong_type(p, "an array of numbers");
  if (it->size() > max_size)
    throw Problem(413, "too-large", "A table is larger than this service accepts",
                  p + ": at most " + std::to_string(max_size) + " values", p);
  std::vector<double> out;
  out.reserve(it->size());
  for (size_t i = 0; i < it->size(); ++i) out.push_back(as_number((*it)[i], p + "/" + std::to_string(i)));
  return out;
}

std::string ObjectReader::string(const char* key, const std::string& fallback, size_t max_length) {
  read_.insert(key);
  const auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return fallback;
  if (!it->is_string()) throw wrong_type(pointer_of(key), "a string");
  const std::string s = it->get<std::string>();
  if (utf8_length(s) > max_length)
    throw invalid_field(pointer_of(key), "must be at most " + std::to_string(max_length) + " characters");
  return s;
}

bool ObjectReader::boolean(const char* key, bool fallback) {
  read_.insert(key);
  const auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return fallback;
  if (!it->is_boolean()) throw wrong_type(pointer_of(key), "true or false");
  return it->get<bool>();
}

void ObjectReader::finish() const {
  for (const auto& item : object_.items()) {
    if (!read_.count(item.key()))
      throw Problem(422, "unknown-field", "A field this service does not know",
                    pointer_ + "/" + pointer_token(item.key()) + ": unknown field (check its spelling)",
                    pointer_ + "/" + pointer_token(item.key()));
  }
}

}  // namespace milstol::api
