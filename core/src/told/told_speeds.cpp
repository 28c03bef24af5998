#include "told/told_speeds.hpp"

#include <cmath>
#include <limits>

#include "milstol/constants.hpp"
#include "speed_search.hpp"

namespace milstol::detail {
namespace {

using constants::knots_per_fps;

constexpr double distance_tolerance_ft = 0.01;
constexpr double energy_tolerance = 1e-7;  // of the limit
constexpr int max_evaluations = 40;
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// Where an increasing f of the speed crosses zero on [lo, hi]: at lo when
// f(lo) >= 0 already, at hi when f(hi) <= 0 still, else the root (to
// `tolerance` in f). NaN from f means its run failed.
struct Crossing {
  enum class Where { at_low_end, inside, at_high_end, failed } where = Where::failed;
  double speed_fps = 0;
};

template <class F>
Crossing crossing(F&& f, double lo, double hi, double tolerance) {
  const double f_lo = f(lo);
  if (std::isnan(f_lo)) return {};
  if (f_lo >= 0.0) return {Crossing::Where::at_low_end, lo};
  const double f_hi = f(hi);
  if (std::isnan(f_hi)) return {};
  if (f_hi <= 0.0) return {Crossing::Where::at_high_end, hi};
  bool failed = false;
  const SpeedRoot root = increasing_root(
      [&](double v) {
        const double value = failed ? 0.0 : f(v);
        if (std::isnan(value)) failed = true;
        return failed ? 0.0 : value;
      },
      lo, f_lo, hi, f_hi, tolerance, max_evaluations);
  if (failed) return {};
  return {Crossing::Where::inside, root.speed_fps};
}

CardSpeed speed(double fps, CardRounding rounding) {
  const double kt = fps * knots_per_fps;
  return {kt, card_speed_kt(kt, rounding)};
}

}  // namespace

RefusalSpeed refusal_speed(ToldRuns& runs, double asda_ft, double vlof_fps) {
  RefusalSpeed out;
  out.available_ft = asda_ft;
  const Crossing c = crossing(
      [&](double v) {
        const std::optional<Abort> a = runs.abort_from(v);
        return a ? a->distance_ft - asda_ft : not_a_number;
      },
      runs.start_airspeed_fps(), vlof_fps, distance_tolerance_ft);
  if (c.where == Crossing::Where::failed) return out;
  if (c.where == Crossing::Where::at_high_end) out.status = RefusalStatus::above_liftoff_speed;
  const std::optional<Abort> a = runs.abort_from(c.speed_fps);
  if (!a) return out;
  out.speed = speed(c.speed_fps, CardRounding::down);
  out.accelerate_stop_distance_ft = a->distance_ft;
  out.stop_time_s = a->stop_time_s;
  return out;
}

MinimumGoSpeed minimum_go_speed(ToldRuns& runs, double available_ft, double vr_fps,
                                std::optional<double> screen_ft) {
  MinimumGoSpeed out;
  out.available_ft = available_ft;
  out.to_screen = screen_ft.has_value();
  auto distance = [&](const TakeoffPath& p) {
    if (!screen_ft) return p.liftoff_distance_ft;
    return p.reached_screen ? p.screen.distance_ft : std::numeric_limits<double>::infinity();
  };
  // The margin rises with the failure speed: the later the engine fails, the shorter the go.
  const Crossing c = crossing(
      [&](double v) {
        const std::optional<TakeoffPath> p = runs.go_from(v, vr_fps, screen_ft);
        return p ? available_ft - distance(*p) : not_a_number;
      },
      runs.start_airspeed_fps(), vr_fps, distance_tolerance_ft);
  if (c.where == Crossing::Where::failed) return out;
  const std::optional<TakeoffPath> p = runs.go_from(c.speed_fps, vr_fps, screen_ft);
  if (!p) return out;
  out.speed = speed(c.speed_fps, CardRounding::up);
  out.go_distance_ft = distance(*p);
  if (c.where == Crossing::Where::at_low_end) out.status = GoStatus::from_brake_release;
  if (c.where == Crossing::Where::at_high_end && out.go_distance_ft > available_ft)
    out.status = screen_ft && !p->reached_screen ? GoStatus::screen_not_reached : GoStatus::above_rotation_speed;
  return out;
}

BrakeEnergySpeed brake_energy_speed(ToldRuns& runs, double limit_ft_lb, int braked_wheels, double vlof_fps,
                                    double vmcg_fps) {
  BrakeEnergySpeed out;
  out.limit_per_brake_ft_lb = limit_ft_lb;
  out.braked_wheels = braked_wheels;
  auto per_brake = [&](double v) {
    const std::optional<Abort> a = runs.abort_from(v);
    return a ? a->brake_energy_ft_lb / braked_wheels : not_a_number;
  };
  out.energy_at_vmcg_per_brake_ft_lb = per_brake(vmcg_fps);
  if (std::isnan(out.energy_at_vmcg_per_brake_ft_lb)) return out;
  const Crossing c = crossing([&](double v) { return per_brake(v) - limit_ft_lb; }, runs.start_airspeed_fps(),
                              vlof_fps, energy_tolerance * limit_ft_lb);
  if (c.where == Crossing::Where::failed) return out;
  out.status = c.where == Crossing::Where::at_high_end ? BrakeEnergyStatus::above_liftoff_speed
                                                       : BrakeEnergyStatus::found;
  out.speed = speed(c.speed_fps, CardRounding::down);
  out.energy_per_brake_ft_lb = per_brake(c.speed_fps);
  return out;
}

}  // namespace milstol::detail
