// S1, the decision speed, from its bounds (docs/method.md, "TOLD: S1").
#include <algorithm>

#include "milstol/told.hpp"

namespace milstol {

DecisionSpeed decision_speed(double vmcg_kt, std::optional<double> minimum_go_kt, double refusal_kt,
                             double rotation_kt, std::optional<double> brake_energy_kt) {
  DecisionSpeed d;
  // Without a go speed up to VR the lower bound is beyond VR: VR is the least it can be.
  const double go_kt = minimum_go_kt.value_or(rotation_kt);
  d.lower_set_by = go_kt > vmcg_kt ? LowerBound::minimum_go_speed : LowerBound::vmcg;
  const double lower_kt = std::max(vmcg_kt, go_kt);
  double upper_kt = refusal_kt;
  d.upper_set_by = UpperBound::refusal_speed;
  if (rotation_kt < upper_kt) {
    upper_kt = rotation_kt;
    d.upper_set_by = UpperBound::rotation_speed;
  }
  if (brake_energy_kt && *brake_energy_kt < upper_kt) {
    upper_kt = *brake_energy_kt;
    d.upper_set_by = UpperBound::brake_energy_speed;
  }
  d.lower = {lower_kt, card_speed_kt(lower_kt, CardRounding::up)};
  d.upper = {upper_kt, card_speed_kt(upper_kt, CardRounding::down)};
  if (!minimum_go_kt) {
    d.status = DecisionStatus::no_go_speed;
    d.shortfall_kt = std::max(0.0, lower_kt - upper_kt);
  } else if (lower_kt > upper_kt) {
    d.status = DecisionStatus::none;
    d.shortfall_kt = lower_kt - upper_kt;
  } else {
    d.status = DecisionStatus::exists;
    d.s1 = d.upper;
  }
  return d;
}

}  // namespace milstol
