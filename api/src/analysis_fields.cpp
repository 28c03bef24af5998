#include "analysis_fields.hpp"

#include "milstol/api/problem.hpp"
#include "milstol/errors.hpp"

namespace milstol::api {

std::string query_pointer(const std::string& field, const std::string& available_pointer,
                          const std::string& conditions_pointer) {
  if (field == "distance_available_ft") return available_pointer;
  if (field == "takeoff_distance_available_ft") return "/runway_length_available_ft";
  for (const char* own : {"landing_distance_available_ft", "min_weight_lb", "max_weight_lb", "weight_tolerance_lb",
                          "min_climb_rate_fpm"})
    if (field == own) return "/" + field;
  if (!conditions_pointer.empty() &&
      (field == "runway_altitude_ft" || field == "headwind_kt" || field.rfind("atmosphere", 0) == 0))
    return conditions_pointer + "/" + field;
  return "/" + field;
}

void check_weight(double weight_lb, const Conditions& conditions, const std::string& pointer) {
  Conditions c = conditions;
  c.weight_lb = weight_lb;
  try {
    validate(c);
  } catch (const InvalidInput& e) {
    throw invalid_field(pointer, e.rule());
  }
}

}  // namespace milstol::api
