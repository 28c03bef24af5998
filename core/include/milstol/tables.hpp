#pragma once
// Table interpolation as the 1973 listing does it.
//  FIND  (1-D): cubic through four points around the argument (INTP2), exact at
//               breakpoints, linear extrapolation on the end interval outside.
//  LOOK  (3-D): four-point Lagrange (LAGRA) along each axis, exact at a
//               breakpoint, linear on the edge interval beyond either end.
// A stencil is the listing's choice of points and their weights for one axis,
// so that several tables sharing breakpoints are interpolated with one search.
#include <array>
#include <string>
#include <vector>

namespace milstol {

struct Stencil {
  int first = 0;   // index of the first point used
  int count = 0;   // 1 (exact breakpoint), 2 (linear) or 4 (cubic)
  std::array<double, 4> weight{};

  double apply(const double* values) const {
    double sum = 0.0;
    for (int i = 0; i < count; ++i) sum += weight[static_cast<size_t>(i)] * values[first + i];
    return sum;
  }
};

// FIND's selection of points for argument x over strictly increasing xs.
Stencil find_stencil(const std::vector<double>& xs, double x);
// LOOK's selection of points for one axis.
Stencil look_stencil(const std::vector<double>& xs, double x);

// Throws InvalidInput unless xs has at least `min_points` finite, strictly
// increasing values. `field` names the array ("aero_tables/alpha_deg").
void check_breakpoints(const std::vector<double>& xs, size_t min_points, const std::string& field);
// Throws InvalidInput unless every value is finite and there are `size` of them.
void check_values(const std::vector<double>& values, size_t size, const std::string& field);

// A 1-D table y(x) interpolated with FIND.
class Table1D {
 public:
  Table1D() = default;
  Table1D(std::vector<double> x, std::vector<double> y, const std::string& name);
  double operator()(double x) const { return find_stencil(x_, x).apply(y_.data()); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
};

struct LiftDrag {
  double cl = 0.0;
  double cd = 0.0;
};

// CL and CD tabulated over alpha (deg) x thrust coefficient x flap (deg),
// alpha varying fastest: index = i + nx*(j + ny*k).
class AeroTable {
 public:
  AeroTable() = default;
  AeroTable(std::vector<double> alpha_deg, std::vector<double> thrust_coefficient,
            std::vector<double> flap_deg, std::vector<double> cl, std::vector<double> cd);

  LiftDrag lookup(double alpha_deg, double thrust_coefficient, double flap_deg) const {
    return lookup(alpha_deg, thrust_coefficient, look_stencil(flap_, flap_deg));
  }
  // With the flap axis stencil computed once per run.
  LiftDrag lookup(double alpha_deg, double thrust_coefficient, const Stencil& flap) const;
  Stencil flap_stencil(double flap_deg) const { return look_stencil(flap_, flap_deg); }

  const std::vector<double>& alpha_deg() const { return alpha_; }
  const std::vector<double>& thrust_coefficient() const { return ct_; }
  const std::vector<double>& flap_deg() const { return flap_; }

 private:
  std::vector<double> alpha_, ct_, flap_, cl_, cd_;
};

}  // namespace milstol
