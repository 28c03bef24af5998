#pragma once
// Gill's (1951) fourth-order Runge-Kutta method in its storage-register form,
// one variable per call, as GINTG drives it. The listing of GILL is missing
// from the report; this follows Gill's paper and GINTG's pass convention:
//   pass 1  first pass of the very first step (the register starts at zero)
//   pass 2  first pass of later steps (the register carries over)
//   pass 3, 4, 5  the second, third and fourth passes.
#include <cmath>

namespace milstol::detail {

inline void gill_pass(double rate, double& y, double& register_q, int pass, double step) {
  constexpr double root_half = 0.70710678118654752440;
  if (pass == 1) register_q = 0.0;
  const double k = step * rate;
  double a, b, c;  // y += a (k - b q); q += 3 a (k - b q) - c k
  switch (pass) {
    case 1:
    case 2: a = 0.5; b = 2.0; c = 0.5; break;
    case 3: a = 1.0 - root_half; b = 1.0; c = 1.0 - root_half; break;
    case 4: a = 1.0 + root_half; b = 1.0; c = 1.0 + root_half; break;
    default: a = 1.0 / 6.0; b = 2.0; c = 0.5; break;
  }
  const double r = a * (k - b * register_q);
  y += r;
  register_q += 3.0 * r - c * k;
}

}  // namespace milstol::detail
