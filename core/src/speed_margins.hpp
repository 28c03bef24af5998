#pragma once
// A far-25 speed against its stall and control-speed margins: V2
// (FAR 25.107(b), (c)) and VREF (25.125(b)(2)).
#include <algorithm>

#include "milstol/results.hpp"

namespace milstol::detail {

inline SpeedMarginCheck speed_margins(double speed_kt, double reference_stall_speed_kt, double stall_margin,
                                      double vmc_kt, double vmc_margin) {
  SpeedMarginCheck c;
  c.speed_kt = speed_kt;
  c.reference_stall_speed_kt = reference_stall_speed_kt;
  c.stall_margin = stall_margin;
  c.vmc_kt = vmc_kt;
  c.vmc_margin = vmc_margin;
  c.minimum_kt = std::max(stall_margin * reference_stall_speed_kt, vmc_margin * vmc_kt);
  c.meets_stall_margin = speed_kt >= stall_margin * reference_stall_speed_kt;
  c.meets_vmc_margin = speed_kt >= vmc_margin * vmc_kt;
  return c;
}

}  // namespace milstol::detail
