#pragma once
#include <cmath>

#include <nlohmann/json.hpp>

namespace milstol::api::detail {

// A number, or null where the solver has no finite value (written on
// purpose: nlohmann would write a NaN as null anyway, and 0 would be a lie).
inline nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace milstol::api::detail
