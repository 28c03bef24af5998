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

// Up to four points and their weights. Stencils over axes of four or more
// points always hold four (unused ones weigh zero), so applying one is a
// fixed four-term sum.
struct Stencil {
  int first = 0;   // index of the first point
  int count = 0;   // 4, or 1 or 2 on an axis of fewer than four points
  std::array<double, 4> weight{};

  double apply(const double* values) const {
    if (count == 4) {
      const double* v = values + first;
      return weight[0] * v[0] + weight[1] * v[1] + weight[2] * v[2] + weight[3] * v[3];
    }
    double sum = 0.0;
    for (int i = 0; i < count; ++i) sum += weight[static_cast<size_t>(i)] * values[first + i];
    return sum;
  }
};

// Throws InvalidInput unless xs has at least `min_points` finite, strictly
// increasing values. `field` names the array ("aero_tables/alpha_deg").
void check_breakpoints(const std::vector<double>& xs, size_t min_points, const std::string& field);
// Throws InvalidInput unless every value is finite and there are `size` of them.
void check_values(const std::vector<double>& values, size_t size, const std::string& field);

// Breakpoints of one axis, with the Lagrange denominators of every window of
// four points computed once.
class Axis {
 public:
  Axis() = default;
  Axis(std::vector<double> x, size_t min_points, const std::string& field);

  Stencil find(double x) const;  // FIND's choice of points
  Stencil look(double x) const;  // LOOK's choice of points
  const std::vector<double>& values() const { return x_; }

 private:
  Stencil exact(int index) const;
  Stencil linear(int first, double x) const;
  Stencil cubic(int first, double x) const;
  std::vector<double> x_;
  std::vector<std::array<double, 4>> inverse_denominator_;  // by window start
};

// A 1-D table y(x) interpolated with FIND.
class Table1D {
 public:
  Table1D() = default;
  Table1D(std::vector<double> x, std::vector<double> y, const std::string& name);
  double operator()(double x) const { return x_.find(x).apply(y_.data()); }
  const Axis& axis() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  Axis x_;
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
    return lookup(alpha_deg, thrust_coefficient, flap_.look(flap_deg));
  }
  // With the flap axis stencil computed once per run.
  LiftDrag lookup(double alpha_deg, double thrust_coefficient, const Stencil& flap) const;
  Stencil flap_stencil(double flap_deg) const { return flap_.look(flap_deg); }

  // The steps of lookup, for a caller that keeps the ones alpha alone
  // decides: CL and CD interpolated over alpha and flap at each of the four
  // thrust-coefficient breakpoints in use, then over the thrust coefficient.
  // Stencils of a NaN argument hold fewer than four points: lookup gives NaN.
  using Rows = std::array<LiftDrag, 4>;
  Stencil alpha_stencil(double alpha_deg) const { return alpha_.look(alpha_deg); }
  Stencil thrust_coefficient_stencil(double ct) const { return ct_.look(ct); }
  Rows rows(const Stencil& alpha, const Stencil& ct, const Stencil& flap) const;
  static LiftDrag across_thrust_coefficient(const Stencil& ct, const Rows& rows) {
    LiftDrag out;
    for (size_t j = 0; j < 4; ++j) {
      out.cl += ct.weight[j] * rows[j].cl;
      out.cd += ct.weight[j] * rows[j].cd;
    }
    return out;
  }

 private:
  Axis alpha_, ct_, flap_;
  std::vector<LiftDrag> cells_;  // CL and CD side by side, alpha fastest
};

}  // namespace milstol
