#pragma once
// The responses every route writes the same way.
#include <nlohmann/json.hpp>

#include "milstol/api/service.hpp"

namespace milstol::api {

// `body` as application/json.
Response json_response(int status, const nlohmann::json& body);

}  // namespace milstol::api
