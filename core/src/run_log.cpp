#include "run_log.hpp"

#include <cmath>
#include <cstdio>

#include "milstol/constants.hpp"

namespace milstol::detail {

void RunLog::row(const Model& m, const FlightState& s, int segment, bool integration_step) {
  if (!options_.record_history || history_truncated_) return;
  if (history_.size() >= options_.limits.max_history_rows) {
    history_truncated_ = true;
    warn("HISTORY_TRUNCATED", Severity::warning,
         "the time history stops after " + std::to_string(options_.limits.max_history_rows) + " rows");
    return;
  }
  using constants::degrees_per_radian;
  HistoryRow r;
  r.segment = segment;
  r.iteration = iteration_;
  r.integration_step = integration_step;
  r.altitude_ft = s.altitude_ft;
  r.flap_deg = m.flap_deg;
  r.weight_lb = s.weight_lb;
  r.airspeed_kt = s.airspeed_fps * constants::knots_per_fps;
  r.rate_of_climb_fpm = 60.0 * s.airspeed_fps * std::sin(s.gamma_rad);
  r.theta_deg = s.theta_rad * degrees_per_radian;
  r.normal_accel_fps2 = s.an_fps2;
  r.cl = s.cl;
  r.lift_lb = s.lift_lb;
  r.thrust_lb = s.gross_thrust_lb;
  r.time_s = s.time_s;
  r.distance_ft = s.xe_ft;
  r.height_ft = s.ze_ft;
  r.gamma_deg = s.gamma_rad * degrees_per_radian;
  r.alpha_deg = s.alpha_rad * degrees_per_radian;
  r.theta_dot_dps = s.pitch_rate_rps * degrees_per_radian;
  r.tangential_accel_fps2 = s.at_fps2;
  r.cd = s.cd;
  r.drag_lb = s.drag_lb;
  r.thrust_alpha_deg = s.thrust_alpha_rad * degrees_per_radian;
  r.throttle = s.throttle;
  history_.push_back(r);
}

bool RunLog::count_step() {
  ++steps_in_segment_;
  if (steps_in_segment_ > options_.limits.max_steps_per_segment) return false;
  if ((steps_in_segment_ & 63) == 0 && past_deadline()) {
    deadline_hit_ = true;
    return false;
  }
  return true;
}

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace milstol::detail
