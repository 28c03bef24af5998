#include "milstol/results.hpp"

namespace milstol {

const char* to_string(TakeoffStatus status) {
  switch (status) {
    case TakeoffStatus::balanced: return "balanced";
    case TakeoffStatus::balanced_at_vmcg: return "balanced_at_vmcg";
    case TakeoffStatus::not_balanced: return "not_balanced";
    case TakeoffStatus::liftoff_attitude_negative: return "liftoff_attitude_negative";
    case TakeoffStatus::liftoff_speed_not_found: return "liftoff_speed_not_found";
    case TakeoffStatus::trim_failed: return "trim_failed";
    case TakeoffStatus::integration_limit: return "integration_limit";
    case TakeoffStatus::deadline_exceeded: return "deadline_exceeded";
    case TakeoffStatus::screen_not_reached: return "screen_not_reached";
  }
  return "unknown";
}

const char* to_string(LandingStatus status) {
  switch (status) {
    case LandingStatus::ok: return "ok";
    case LandingStatus::nosewheel_first: return "nosewheel_first";
    case LandingStatus::gamma_not_negative: return "gamma_not_negative";
    case LandingStatus::approach_speed_not_found: return "approach_speed_not_found";
    case LandingStatus::trim_failed: return "trim_failed";
    case LandingStatus::integration_limit: return "integration_limit";
    case LandingStatus::deadline_exceeded: return "deadline_exceeded";
  }
  return "unknown";
}

const char* to_string(Severity severity) {
  switch (severity) {
    case Severity::info: return "info";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "unknown";
}

const char* to_string(V1Bound bound) {
  switch (bound) {
    case V1Bound::none: return "none";
    case V1Bound::vmcg: return "vmcg";
    case V1Bound::vr: return "vr";
  }
  return "unknown";
}

}  // namespace milstol
