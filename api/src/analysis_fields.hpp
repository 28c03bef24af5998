#pragma once
// The request fields of the planner analyses (weight limits, sensitivities,
// charts): what the core's complaints name, and the weights of a search range.
#include <limits>
#include <string>

#include "milstol/conditions.hpp"

namespace milstol::api {

// An optional number the request did not give.
inline constexpr double absent = std::numeric_limits<double>::quiet_NaN();

// The request field that the core's complaint about a weight-limit query
// names: `available_pointer` for its distance available, `conditions_pointer`
// for the conditions' fields.
std::string query_pointer(const std::string& field, const std::string& available_pointer,
                          const std::string& conditions_pointer);

// A weight of the search range, checked as a weight of a run is.
void check_weight(double weight_lb, const Conditions& conditions, const std::string& pointer);

}  // namespace milstol::api
