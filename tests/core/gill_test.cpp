// Gill's method: fourth order on y' = y, and the register form behaving as
// GINTG drives it.
#include "gill.hpp"

#include <gtest/gtest.h>

#include <cmath>

using milstol::detail::gill_pass;

namespace {

// Integrate y' = y from 0 to 1 the way GINTG does: pass 1 on the first step,
// pass 2 on later ones, then 3, 4, 5.
double integrate_exponential(int steps) {
  const double h = 1.0 / steps;
  double y = 1.0, q = 0.0;
  int pass = 1;
  for (int n = 0; n < steps; ++n) {
    for (;;) {
      const double rate = y;
      gill_pass(rate, y, q, pass, h);
      if (pass == 5) {
        pass = 2;
        break;
      }
      pass = (pass == 1) ? 3 : pass + 1;
    }
  }
  return y;
}

TEST(Gill, OneStepIsTheFourthOrderTaylorPolynomial) {
  const double h = 0.1;
  const double expected = 1 + h + h * h / 2 + h * h * h / 6 + h * h * h * h / 24;
  EXPECT_NEAR(integrate_exponential(10) , std::pow(expected, 10), 1e-13);
}

TEST(Gill, ErrorFallsSixteenfoldPerHalving) {
  const double e = std::exp(1.0);
  // Third order would give 8, fifth 32; the ratio tends to 16 from below.
  double previous = std::abs(integrate_exponential(10) - e);
  for (int steps : {20, 40, 80}) {
    const double error = std::abs(integrate_exponential(steps) - e);
    const double ratio = previous / error;
    EXPECT_GT(ratio, 15.0) << steps;
    EXPECT_LT(ratio, 16.5) << steps;
    previous = error;
  }
}

TEST(Gill, ConstantRateIsExactEveryPass) {
  // theta' = Q: the attitude after the third pass is already the step's end,
  // which is what TAKEOFF's zero-attitude test relies on.
  double theta = 0.3, q = 0.0;
  gill_pass(-0.14, theta, q, 1, 0.2);
  gill_pass(-0.14, theta, q, 3, 0.2);
  gill_pass(-0.14, theta, q, 4, 0.2);
  EXPECT_NEAR(theta, 0.3 - 0.028, 1e-15);
  gill_pass(-0.14, theta, q, 5, 0.2);
  EXPECT_NEAR(theta, 0.3 - 0.028, 1e-15);
  EXPECT_NEAR(q, 0.0, 1e-15);
}

}  // namespace
