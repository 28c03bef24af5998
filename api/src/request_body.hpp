#pragma once
#include <nlohmann/json.hpp>
#include <string_view>

namespace milstol::api {

struct BodyLimits {
  size_t max_depth = 32;
  // Values (numbers, strings, arrays, objects...) a body may hold: bounds the
  // memory of the parsed document whatever its text looks like ("[{},{},...]"
  // takes some 30 times its size once parsed).
  size_t max_values = 262144;
};

// Parses a JSON request body. Text that is not UTF-8, malformed JSON or
// nesting deeper than the limit is a 400 Problem saying where; more values
// than the limit a 413; a number beyond a double's range a 422 naming it.
nlohmann::json parse_request_body(std::string_view body, const BodyLimits& limits);

}  // namespace milstol::api
