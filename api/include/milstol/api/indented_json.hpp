#pragma once
// Compact JSON text indented as nlohmann's dump(2) writes the same document,
// without parsing it: what `milstol deck --json` prints of the service's
// answer.
#include <string>
#include <string_view>

namespace milstol::api {

// `compact` must be what dump_text() writes (no whitespace outside strings);
// members stay in the order they have, so the result equals
// json::parse(compact).dump(2) when every object's members are in key order.
std::string indented_json(std::string_view compact);

}  // namespace milstol::api
