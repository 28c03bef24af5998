#include "request_body.hpp"

#include "milstol/api/problem.hpp"

namespace milstol::api {
namespace {

// The deepest nesting of arrays and objects, outside strings.
size_t nesting_depth(std::string_view text, size_t stop_above) {
  size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > stop_above) return deepest;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

nlohmann::json parse_request_body(std::string_view body, size_t max_depth) {
  if (body.empty()) throw Problem(400, "malformed-json", "The body is not JSON", "the request body is empty");
  if (nesting_depth(body, max_depth) > max_depth)
    throw Problem(400, "too-deep", "The JSON nests too deeply",
                  "arrays and objects nest more than " + std::to_string(max_depth) + " levels deep");
  try {
    return nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    throw Problem(400, "malformed-json", "The body is not valid JSON",
                  "byte " + std::to_string(e.byte) + ": " + (colon == std::string::npos ? what : what.substr(colon)));
  } catch (const nlohmann::json::exception& e) {
    throw Problem(400, "malformed-json", "The body is not valid JSON", e.what());
  }
}

}  // namespace milstol::api
