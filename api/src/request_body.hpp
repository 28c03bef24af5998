#pragma once
#include <nlohmann/json.hpp>
#include <string_view>

namespace milstol::api {

// Parses a JSON request body; malformed JSON, or nesting deeper than
// `max_depth`, is a 400 Problem saying where.
nlohmann::json parse_request_body(std::string_view body, size_t max_depth);

}  // namespace milstol::api
