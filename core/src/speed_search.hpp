#pragma once
// The speed at which an increasing function of speed (a distance margin)
// crosses zero, for the far-25 V1 searches.
#include <cmath>

namespace milstol::detail {

struct SpeedRoot {
  double speed_fps = 0;
  double value = 0;  // the function there
  int evaluations = 0;
};

// f increases with speed; f(lo) = f_lo < 0 < f_hi = f(hi). Illinois
// regula falsi (bisection when a value is not finite) until |f| <=
// tolerance (that point is returned) or the bracket is 10^-6 ft/s wide (its
// end with f <= 0 is returned).
template <class F>
SpeedRoot increasing_root(F&& f, double lo, double f_lo, double hi, double f_hi, double tolerance,
                          int max_evaluations) {
  SpeedRoot out{lo, f_lo, 0};
  int retained = 0;  // +1: lo kept last time, -1: hi kept
  double scaled_lo = f_lo, scaled_hi = f_hi;
  while (out.evaluations < max_evaluations && hi - lo > 1e-6) {
    double x = 0.5 * (lo + hi);
    if (std::isfinite(scaled_lo) && std::isfinite(scaled_hi) && scaled_hi > scaled_lo)
      x = lo - scaled_lo * (hi - lo) / (scaled_hi - scaled_lo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    ++out.evaluations;
    if (fx <= 0.0) {
      lo = x;
      scaled_lo = fx;
      out = {x, fx, out.evaluations};
      if (retained == -1) scaled_hi *= 0.5;
      retained = -1;
      if (fx >= -tolerance) break;
    } else {
      hi = x;
      scaled_hi = fx;
      if (retained == 1) scaled_lo *= 0.5;
      retained = 1;
      if (fx <= tolerance) {
        out = {x, fx, out.evaluations};
        break;
      }
    }
  }
  return out;
}

}  // namespace milstol::detail
