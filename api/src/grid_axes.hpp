#pragma once
// The axes and rules of a grid, read and checked: the matrix's, and the
// charts' (which have one "headwind_kt" instead of a "headwinds_kt" axis).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/conditions.hpp"

namespace milstol::api {

struct Grid {
  std::vector<double> weights_lb, altitudes_ft, headwinds_kt;
  std::vector<AtmosphereSpec> atmospheres;
  std::optional<TakeoffRules> takeoff;
  std::optional<LandingRules> landing;
  size_t size() const { return weights_lb.size() * altitudes_ft.size() * headwinds_kt.size() * atmospheres.size(); }
};

enum class HeadwindInput { axis, single };

// Reads the axes and the rules, refusing empty axes and a grid without rules.
Grid read_grid_axes(ObjectReader& r, HeadwindInput headwind);
// 422 grid-too-large when `cases` is over `max_cases`; `how` says how they were counted.
void check_grid_size(size_t cases, size_t max_cases, const std::string& how);
// Checks every axis value with the core's rules, naming the element that breaks one.
void validate_grid_axes(const Grid& g, HeadwindInput headwind);

}  // namespace milstol::api
