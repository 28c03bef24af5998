#include "told/brake_energy.hpp"

#include <algorithm>
#include <cmath>

#include "integration.hpp"
#include "milstol/constants.hpp"

namespace milstol::detail {
namespace {

constexpr double max_panel_kt = 0.5;

}  // namespace

BrakeWork brake_work(const Model& m, FlightState s, double rolling_friction) {
  BrakeWork out;
  const double braked_fps = s.xe_dot - s.headwind_fps;
  if (!(braked_fps > 0.0)) return out;
  const int evaluations_before = s.equation_evaluations;
  // dE/du = F_b u / |a| at ground speed u.
  auto integrand = [&](double ground_fps) {
    s.xe_dot = ground_fps + s.headwind_fps;
    s.ze_dot = 0.0;
    s.theta_rad = 0.0;
    evaluate_at_state(m, s, EomMode::ground);
    const double normal_lb = std::max(0.0, -s.excess_lift_lb);
    const double mu = s.wet_braking ? m.braking.at(ground_fps * constants::knots_per_fps) : s.friction;
    const double brake_lb = std::max(0.0, mu - rolling_friction) * normal_lb;
    if (!(s.ax_fps2 < 0.0)) out.stops = false;
    return out.stops ? brake_lb * ground_fps / -s.ax_fps2 : 0.0;
  };
  int panels = static_cast<int>(std::ceil(braked_fps * constants::knots_per_fps / max_panel_kt));
  panels = std::max(2, panels + panels % 2);
  const double h = braked_fps / panels;
  double sum = integrand(0.0) + integrand(braked_fps);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * integrand(i * h);
  out.energy_ft_lb = out.stops ? sum * h / 3.0 : 0.0;
  out.evaluations = s.equation_evaluations - evaluations_before;
  return out;
}

}  // namespace milstol::detail
