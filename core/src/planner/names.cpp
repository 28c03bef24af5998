#include "milstol/planner.hpp"

namespace milstol {

const char* to_string(WeightLimitStatus s) {
  switch (s) {
    case WeightLimitStatus::found: return "found";
    case WeightLimitStatus::max_weight_fits: return "max_weight_fits";
    case WeightLimitStatus::none_fits: return "none_fits";
    case WeightLimitStatus::deadline_exceeded: return "deadline_exceeded";
  }
  return "unknown";
}

const char* to_string(BindingConstraint b) {
  switch (b) {
    case BindingConstraint::field_length: return "field_length";
    case BindingConstraint::climb_rate: return "climb_rate";
    case BindingConstraint::max_weight: return "max_weight";
    case BindingConstraint::solver_status: return "solver_status";
    case BindingConstraint::takeoff_run_available: return "takeoff_run_available";
    case BindingConstraint::takeoff_distance_available: return "takeoff_distance_available";
    case BindingConstraint::accelerate_stop_distance_available: return "accelerate_stop_distance_available";
    case BindingConstraint::climb_gradient: return "climb_gradient";
    case BindingConstraint::landing_distance_available: return "landing_distance_available";
    case BindingConstraint::crosswind: return "crosswind";
    case BindingConstraint::decision_speed: return "decision_speed";
  }
  return "unknown";
}

const char* to_string(DifferenceScheme s) {
  switch (s) {
    case DifferenceScheme::central: return "central";
    case DifferenceScheme::forward: return "forward";
    case DifferenceScheme::backward: return "backward";
    case DifferenceScheme::comparison: return "comparison";
  }
  return "unknown";
}

}  // namespace milstol
