#pragma once
// The request fields of the planner analyses (weight limits, sensitivities,
// charts): what the core's complaints name, and the weights of a search range.
#include <limits>
#include <optional>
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

// The one distance a weight limit holds the run's own figure (balanced field
// length, total landing distance) against: the distance available given, or
// the runway's declared one (TORA, LDA) under milstol-1973; none under
// far-25 on declared distances, where several bind.
std::optional<double> compared_distance_ft(std::optional<double> given_ft, std::optional<double> declared_ft,
                                           RuleSet rules);

// A weight of the search range, checked as a weight of a run is.
void check_weight(double weight_lb, const Conditions& conditions, const std::string& pointer);

}  // namespace milstol::api
