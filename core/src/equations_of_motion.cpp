#include "equations_of_motion.hpp"

#include <cmath>

#include "aerodynamics.hpp"
#include "milstol/constants.hpp"
#include "propulsion.hpp"
#include "trim.hpp"

namespace milstol::detail {
namespace {

// AEQFM's DATA: tolerances on the normal and tangential load-factor errors,
// and the perturbations of alpha (0.2 deg) and throttle.
constexpr double normal_tolerance_g = 0.0002;
constexpr double tangential_tolerance_g = 0.0002;
constexpr double alpha_perturbation_rad = 0.0034906584;
constexpr double throttle_perturbation = -0.02;
constexpr int max_trim_evaluations = 33;

// The modes that describe the aircraft on the runway or integrated along it;
// the steady-flight trims (3, 4, 6) are in the horizon's frame.
bool in_runway_frame(EomMode mode) {
  return mode == EomMode::ground || mode == EomMode::given_alpha_gamma || mode == EomMode::solve_alpha_tangential;
}

struct Residuals {
  double normal_g;      // ACN
  double tangential_g;  // ACT
};

// Labels 120-180: forces and accelerations at the current state.
Residuals evaluate(const Model& m, FlightState& s, EomMode mode, double target_gt, double target_gn) {
  ++s.equation_evaluations;
  const double g_per_weight = constants::gravity_fps2 / s.weight_lb;  // RECPM
  evaluate_thrust(m, s);
  evaluate_lift_drag(m, s);  // sets thrust_alpha_rad and its sine and cosine
  const double sin_th = s.thrust_alpha_trig.sin();
  const double cos_th = s.thrust_alpha_trig.cos();
  const double along_path = s.gross_thrust_lb * cos_th - s.drag_lb - s.ram_drag_lb;  // TMIND
  double sin_gamma, cos_gamma;
  if (mode == EomMode::solve_alpha_gamma) {
    sin_gamma = along_path / s.weight_lb - target_gt;
    s.gamma_rad = std::asin(sin_gamma);
    cos_gamma = std::cos(s.gamma_rad);
  } else {
    s.gamma_trig.at(s.gamma_rad);
    sin_gamma = s.gamma_trig.sin();
    cos_gamma = s.gamma_trig.cos();
  }
  // On a sloped runway the integrated segments and the liftoff trim are
  // written in the runway's frame (x along it, z normal to it): the weight's
  // components take the path's angle to the horizon, gamma + slope.
  double weight_sin = sin_gamma, weight_cos = cos_gamma;
  if (m.sloped && in_runway_frame(mode)) {
    weight_sin = sin_gamma * m.slope_cos + cos_gamma * m.slope_sin;
    weight_cos = cos_gamma * m.slope_cos - sin_gamma * m.slope_sin;
  }
  s.excess_lift_lb = s.lift_lb + s.gross_thrust_lb * sin_th - s.weight_lb * weight_cos;
  s.an_fps2 = s.excess_lift_lb * g_per_weight;
  double coefficient = s.friction;
  if (s.wet_braking) coefficient = m.braking.at((s.xe_dot - s.headwind_fps) * constants::knots_per_fps);
  const double friction =
      (mode == EomMode::ground && s.excess_lift_lb < 0.0) ? coefficient * s.excess_lift_lb : 0.0;
  s.at_fps2 = (along_path + friction - s.weight_lb * weight_sin) * g_per_weight;
  s.ax_fps2 = s.at_fps2 * cos_gamma - s.an_fps2 * sin_gamma;
  s.az_fps2 = s.an_fps2 * cos_gamma + s.at_fps2 * sin_gamma;
  return {s.an_fps2 / constants::gravity_fps2 - target_gn, s.at_fps2 / constants::gravity_fps2 - target_gt};
}

}  // namespace

void equations_of_motion(const Model& m, FlightState& s, EomMode mode) {
  // Labels 70-100: the load factors aimed at (AGT, AGN).
  double target_gt = 0.0, target_gn = 0.0;
  switch (mode) {
    case EomMode::ground:
    case EomMode::given_alpha_gamma: break;
    case EomMode::solve_alpha_gamma:
    case EomMode::solve_alpha_throttle: target_gt = s.gt; target_gn = s.gn - 1.0; break;
    case EomMode::solve_alpha_normal: target_gt = s.gt; break;
    case EomMode::solve_alpha_tangential: target_gn = s.gn - 1.0; break;
  }
  if (mode == EomMode::ground || mode == EomMode::given_alpha_gamma) {
    evaluate(m, s, mode, target_gt, target_gn);
    return;
  }

  const bool two_unknowns = mode == EomMode::solve_alpha_throttle;
  const int n = two_unknowns ? 2 : 1;
  const double perturbation[2] = {alpha_perturbation_rad, throttle_perturbation};
  const double scale = m.numerics.trim_tolerance_scale;
  double tolerance[2] = {normal_tolerance_g * scale, tangential_tolerance_g * scale};
  if (mode == EomMode::solve_alpha_normal) tolerance[0] = tangential_tolerance_g * scale;
  Trim trim;
  for (int evaluations = 0;; ++evaluations) {
    const Residuals r = evaluate(m, s, mode, target_gt, target_gn);
    const double a[2] = {mode == EomMode::solve_alpha_normal ? r.tangential_g : r.normal_g, r.tangential_g};
    double v[2] = {s.alpha_rad, s.throttle};
    if (!std::isfinite(a[0]) || !std::isfinite(a[1])) {
      s.trim_singular = true;
      return;
    }
    const Trim::Step step = trim.step(n, a, v, perturbation, tolerance);
    if (step == Trim::Step::converged) return;
    if (step == Trim::Step::singular) {
      s.trim_singular = true;
      return;
    }
    if (evaluations + 1 > max_trim_evaluations) {
      ++s.trim_failures;  // IERR = 3: the state is left at the last point evaluated
      return;
    }
    s.alpha_rad = v[0];
    if (two_unknowns) s.throttle = v[1];
  }
}

}  // namespace milstol::detail
