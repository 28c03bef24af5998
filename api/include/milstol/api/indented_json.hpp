#pragma once
// Compact JSON text indented as nlohmann's dump(2) writes the same document,
// without parsing it: what `milstol deck --json` prints of the service's
// answer.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace milstol::api {

// `compact` must be what dump_text() writes (no whitespace outside strings);
// members stay in the order they have, so the result equals
// json::parse(compact).dump(2) when every object's members are in key order.
std::string indented_json(std::string_view compact);

// The same text handed to `write` in pieces, in order, each of at most
// `piece_bytes` (or one token, when a string is longer): a large answer is
// printed without being held whole a second time.
void write_indented_json(std::string_view compact, const std::function<void(std::string_view)>& write,
                         size_t piece_bytes = 64 * 1024);

}  // namespace milstol::api
