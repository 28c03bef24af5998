// How the card prints its figures (docs/method.md, "TOLD: card rounding").
#include <cmath>

#include "milstol/told.hpp"

namespace milstol {
namespace {

// A figure this close to a whole unit is that unit: the searches' last
// digits must not move a printed knot.
constexpr double snap_kt = 1e-6;
constexpr double snap_ft = 1e-6;
constexpr double distance_unit_ft = 10.0;
constexpr double check_margin_kt = 10.0;
constexpr double check_step_kt = 5.0;

}  // namespace

double card_speed_kt(double speed_kt, CardRounding rounding) {
  const double nearest = std::round(speed_kt);
  if (std::abs(speed_kt - nearest) <= snap_kt) return nearest;
  switch (rounding) {
    case CardRounding::down: return std::floor(speed_kt);
    case CardRounding::up: return std::ceil(speed_kt);
    case CardRounding::nearest: return nearest;
  }
  return nearest;
}

double card_distance_ft(double distance_ft) {
  const double units = distance_ft / distance_unit_ft;
  const double nearest = std::round(units);
  if (std::abs(units - nearest) * distance_unit_ft <= snap_ft) return nearest * distance_unit_ft;
  return std::ceil(units) * distance_unit_ft;
}

double acceleration_check_speed_kt(double decision_speed_kt) {
  const double s1_kt = card_speed_kt(decision_speed_kt, CardRounding::down);
  return std::max(0.0, check_step_kt * std::floor((s1_kt - check_margin_kt) / check_step_kt));
}

}  // namespace milstol
