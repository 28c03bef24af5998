// FIND and LOOK: exact on cubic data, exact at breakpoints, linear beyond
// the ends, and the listing's choice of the four points.
#include "milstol/tables.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "milstol/errors.hpp"

using namespace milstol;

namespace {

double cubic(double x) { return 0.5 * x * x * x - 2.0 * x * x + 3.0 * x - 7.0; }

const std::vector<double> uneven = {-3.0, -1.0, 0.5, 2.0, 4.5, 5.0, 8.0};

TEST(Find, ExactOnCubicDataInside) {
  std::vector<double> y;
  for (double x : uneven) y.push_back(cubic(x));
  const Table1D t(uneven, y, "t");
  for (double x = -3.0; x <= 8.0; x += 0.173) EXPECT_NEAR(t(x), cubic(x), 1e-9) << x;
}

TEST(Find, ExactAtBreakpoints) {
  const std::vector<double> y = {1, 4, 9, 16, 25, 36, 49};
  const Table1D t(uneven, y, "t");
  for (size_t i = 0; i < uneven.size(); ++i) EXPECT_EQ(t(uneven[i]), y[i]);
}

TEST(Find, LinearBeyondTheEnds) {
  const std::vector<double> y = {1, 4, 9, 16, 25, 36, 49};
  const Table1D t(uneven, y, "t");
  // Below: the first interval's line; above: the last interval's.
  EXPECT_NEAR(t(-5.0), 1.0 + (-5.0 + 3.0) * (4.0 - 1.0) / 2.0, 1e-12);
  EXPECT_NEAR(t(10.0), 49.0 + (10.0 - 8.0) * (49.0 - 36.0) / 3.0, 1e-12);
}

TEST(Find, UsesTheFourPointsTheListingChooses) {
  // y = x^4 is not reproduced by a cubic, so the value tells which points were
  // used. Between XC(3) and XC(4) (I = 3) FIND takes points 2..5.
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
  std::vector<double> y;
  for (double v : x) y.push_back(v * v * v * v);
  const Table1D t(x, y, "t");
  auto cubic_through = [&](int first, double at) {
    double sum = 0;
    for (int i = first; i < first + 4; ++i) {
      double w = 1;
      for (int j = first; j < first + 4; ++j)
        if (j != i) w *= (at - x[j]) / (x[i] - x[j]);
      sum += w * y[i];
    }
    return sum;
  };
  EXPECT_NEAR(t(2.5), cubic_through(1, 2.5), 1e-9);  // interior: centred
  EXPECT_NEAR(t(0.5), cubic_through(0, 0.5), 1e-9);  // first intervals: points 1..4
  EXPECT_NEAR(t(1.5), cubic_through(0, 1.5), 1e-9);
  EXPECT_NEAR(t(5.5), cubic_through(3, 5.5), 1e-9);  // last intervals: points N-3..N
  EXPECT_NEAR(t(4.5), cubic_through(3, 4.5), 1e-9);
}

TEST(Find, TwoOrThreePointsInterpolateLinearly) {
  const Table1D t({0.0, 10.0, 20.0}, {0.0, 100.0, 400.0}, "t");
  EXPECT_NEAR(t(5.0), 50.0, 1e-12);
  EXPECT_NEAR(t(15.0), 250.0, 1e-12);
  EXPECT_NEAR(t(30.0), 700.0, 1e-12);
}

// A separable cubic in three variables: LOOK must be exact inside.
double f3(double a, double c, double z) { return cubic(a) * (1.0 + 0.1 * c * c * c) + 0.01 * z * z * z - a * z; }

struct Grid {
  std::vector<double> a = {-4, 0, 4, 8, 12, 16, 20};
  std::vector<double> c = {0, 1, 3, 5};
  std::vector<double> z = {0, 30, 60, 80};
  std::vector<double> cl, cd;
  Grid() {
    for (double zk : z)
      for (double cj : c)
        for (double ai : a) {
          cl.push_back(f3(ai, cj, zk));
          cd.push_back(2.0 * f3(ai, cj, zk) + 1.0);
        }
  }
  AeroTable table() const { return AeroTable(a, c, z, cl, cd); }
};

TEST(Look, ExactOnCubicDataInside) {
  const Grid g;
  const AeroTable t = g.table();
  for (double a = -4; a <= 20; a += 1.7)
    for (double c = 0; c <= 5; c += 0.6)
      for (double z = 0; z <= 80; z += 7.3) {
        const LiftDrag r = t.lookup(a, c, z);
        ASSERT_NEAR(r.cl, f3(a, c, z), 1e-7 * (1 + std::abs(f3(a, c, z)))) << a << " " << c << " " << z;
        ASSERT_NEAR(r.cd, 2.0 * f3(a, c, z) + 1.0, 2e-7 * (1 + std::abs(f3(a, c, z))));
      }
}

TEST(Look, ExactAtGridPoints) {
  const Grid g;
  const AeroTable t = g.table();
  EXPECT_EQ(t.lookup(8, 3, 60).cl, f3(8, 3, 60));
  EXPECT_EQ(t.lookup(-4, 0, 0).cl, f3(-4, 0, 0));
  EXPECT_EQ(t.lookup(20, 5, 80).cd, 2.0 * f3(20, 5, 80) + 1.0);
}

TEST(Look, LinearAtAndBeyondTheEdges) {
  const Grid g;
  const AeroTable t = g.table();
  // Beyond alpha = 20 at grid values of the other axes: the last interval's line.
  const double y16 = f3(16, 1, 30), y20 = f3(20, 1, 30);
  EXPECT_NEAR(t.lookup(26, 1, 30).cl, y20 + (26 - 20) * (y20 - y16) / 4.0, 1e-9);
  // Below CT = 0: the first interval's line.
  const double c0 = f3(8, 0, 60), c1 = f3(8, 1, 60);
  EXPECT_NEAR(t.lookup(8, -0.5, 60).cl, c0 - 0.5 * (c1 - c0), 1e-9);
  // Between the first two breakpoints LOOK uses points 1..4, not a line.
  EXPECT_NEAR(t.lookup(-2, 1, 30).cl, f3(-2, 1, 30), 1e-9);
}

TEST(Look, SampleDeckValueReproducesTheReportsStopRow) {
  // The report's aborted-run end: alpha 0, CT 0, flap 25 gives CL 1.04977,
  // CD 0.18691 (-0.95023 and 0.43691 printed, with the dumpers' increments).
  const AeroTable t({-4, 0, 4, 8}, {0, 1, 3, 5}, {0, 30, 60, 80},
                    [] {
                      std::vector<double> v(64, 0.0);
                      const double cl_alpha0[4] = {0.03, 1.19, 1.65, 1.65};
                      for (int k = 0; k < 4; ++k)
                        for (int j = 0; j < 4; ++j) v[1 + 4 * (j + 4 * k)] = cl_alpha0[k];
                      return v;
                    }(),
                    std::vector<double>(64, 0.0));
  EXPECT_NEAR(t.lookup(0, 0, 25).cl, 1.04977, 5e-6);
}

TEST(TableValidation, NamesTheTableAndIndex) {
  try {
    AeroTable({0, 1, 1, 2}, {0, 1, 2, 3}, {0, 1, 2, 3}, std::vector<double>(64), std::vector<double>(64));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "alpha_deg/2");
    EXPECT_EQ(e.rule(), "breakpoints must be strictly increasing");
  }
  try {
    AeroTable({0, 1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3}, std::vector<double>(63), std::vector<double>(64));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "lift_coefficient");
  }
  std::vector<double> with_nan(64, 1.0);
  with_nan[17] = std::nan("");
  try {
    AeroTable({0, 1, 2, 3}, {0, 1, 2, 3}, {0, 1, 2, 3}, std::vector<double>(64), with_nan);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "drag_coefficient/17");
  }
  EXPECT_THROW(AeroTable({0, 1, 2}, {0, 1, 2, 3}, {0, 1, 2, 3}, std::vector<double>(48), std::vector<double>(48)),
               InvalidInput);
}

}  // namespace
