#pragma once
// The part of a CL/CD lookup that alpha alone decides, kept between the
// evaluations of one run. The flap is fixed for the run, and on the ground
// the attitude and the path stay level, so alpha stays at the wing incidence
// for whole segments while only the thrust coefficient moves: then only the
// interpolation across the thrust coefficient is redone. The kept values are
// AeroTable's own intermediate results, so a lookup is bit for bit
// AeroTable::lookup's.
#include <bit>
#include <cstdint>
#include <limits>

#include "milstol/tables.hpp"

namespace milstol::detail {

class KeptAeroRows {
 public:
  // CL and CD at (alpha, CT) for the run's flap stencil. One object serves
  // one run: its table and flap never change.
  LiftDrag lookup(const AeroTable& table, const Stencil& flap, double alpha_deg, double ct) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Stencil c = table.thrust_coefficient_stencil(ct);
    if (c.count != 4 || flap.count != 4) return {nan, nan};  // a NaN argument
    const uint64_t alpha_bits = std::bit_cast<uint64_t>(alpha_deg);
    if (!valid_ || alpha_bits != alpha_bits_ || c.first != ct_first_) {
      const Stencil a = table.alpha_stencil(alpha_deg);
      if (a.count != 4) return {nan, nan};
      rows_ = table.rows(a, c, flap);
      valid_ = true;
      alpha_bits_ = alpha_bits;
      ct_first_ = c.first;
    }
    return AeroTable::across_thrust_coefficient(c, rows_);
  }

 private:
  bool valid_ = false;
  uint64_t alpha_bits_ = 0;  // the alpha (deg) the rows were interpolated at
  int ct_first_ = 0;         // the first of their four thrust-coefficient breakpoints
  AeroTable::Rows rows_{};
};

}  // namespace milstol::detail
