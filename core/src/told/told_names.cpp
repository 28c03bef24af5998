#include "milstol/told.hpp"

namespace milstol {

const char* to_string(RefusalStatus s) {
  switch (s) {
    case RefusalStatus::found: return "found";
    case RefusalStatus::above_liftoff_speed: return "above_liftoff_speed";
  }
  return "unknown";
}

const char* to_string(GoStatus s) {
  switch (s) {
    case GoStatus::found: return "found";
    case GoStatus::from_brake_release: return "from_brake_release";
    case GoStatus::above_rotation_speed: return "above_rotation_speed";
    case GoStatus::screen_not_reached: return "screen_not_reached";
  }
  return "unknown";
}

const char* to_string(BrakeEnergyStatus s) {
  switch (s) {
    case BrakeEnergyStatus::found: return "found";
    case BrakeEnergyStatus::above_liftoff_speed: return "above_liftoff_speed";
    case BrakeEnergyStatus::not_given: return "not_given";
  }
  return "unknown";
}

const char* to_string(DecisionStatus s) {
  switch (s) {
    case DecisionStatus::exists: return "exists";
    case DecisionStatus::none: return "none";
    case DecisionStatus::no_go_speed: return "no_go_speed";
  }
  return "unknown";
}

const char* to_string(LowerBound b) {
  switch (b) {
    case LowerBound::vmcg: return "vmcg";
    case LowerBound::minimum_go_speed: return "minimum_go_speed";
  }
  return "unknown";
}

const char* to_string(UpperBound b) {
  switch (b) {
    case UpperBound::refusal_speed: return "refusal_speed";
    case UpperBound::rotation_speed: return "rotation_speed";
    case UpperBound::brake_energy_speed: return "brake_energy_speed";
  }
  return "unknown";
}

const char* to_string(ToldStatus s) {
  switch (s) {
    case ToldStatus::ok: return "ok";
    case ToldStatus::no_decision_speed: return "no_decision_speed";
    case ToldStatus::takeoff_not_solved: return "takeoff_not_solved";
    case ToldStatus::deadline_exceeded: return "deadline_exceeded";
  }
  return "unknown";
}

}  // namespace milstol
