#pragma once
// Client text at the service's edges: UTF-8 checked where it enters, and
// JSON written in a way that cannot throw on text that slipped past a check.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace milstol::api {

// The offset of the first byte that does not belong to well-formed UTF-8
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or
// nothing when all of `text` is well formed.
std::optional<size_t> first_invalid_utf8(std::string_view text);

// The number of code points of well-formed UTF-8 text (what a length limit
// "in characters" counts).
size_t utf8_length(std::string_view text);

// `text` with every byte outside well-formed UTF-8 written as \xHH and every
// control character as \xHH, for quoting client text in an error message.
std::string quoted_for_message(std::string_view text, size_t max_bytes = 120);

// json::dump() with invalid UTF-8 replaced by U+FFFD instead of throwing
// type_error.316: every JSON the service writes goes through here.
std::string dump_text(const nlohmann::json& j);

}  // namespace milstol::api
