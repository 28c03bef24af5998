#include "milstol/tables.hpp"

#include <cmath>
#include <limits>

#include "milstol/errors.hpp"

namespace milstol {
namespace {

Stencil exact(int index) {
  Stencil s;
  s.first = index;
  s.count = 1;
  s.weight[0] = 1.0;
  return s;
}

// ALIN on the interval [first, first+1].
Stencil linear(const std::vector<double>& xs, int first, double x) {
  Stencil s;
  s.first = first;
  s.count = 2;
  const double t = (x - xs[static_cast<size_t>(first)]) /
                   (xs[static_cast<size_t>(first) + 1] - xs[static_cast<size_t>(first)]);
  s.weight[0] = 1.0 - t;
  s.weight[1] = t;
  return s;
}

// Lagrange weights of the cubic through xs[first..first+3] (LAGRA, INTP2).
Stencil cubic(const std::vector<double>& xs, int first, double x) {
  Stencil s;
  s.first = first;
  s.count = 4;
  const double* p = xs.data() + first;
  for (int i = 0; i < 4; ++i) {
    double w = 1.0;
    for (int j = 0; j < 4; ++j) {
      if (j != i) w *= (x - p[j]) / (p[i] - p[j]);
    }
    s.weight[static_cast<size_t>(i)] = w;
  }
  return s;
}

Stencil not_a_number() {
  Stencil s = exact(0);
  s.weight[0] = std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace

Stencil find_stencil(const std::vector<double>& xs, double x) {
  const int n = static_cast<int>(xs.size());
  if (std::isnan(x)) return not_a_number();
  if (x < xs.front()) return linear(xs, 0, x);
  if (x > xs.back()) return linear(xs, n - 2, x);
  // DO 10: the first interval [XC(I), XC(I+1)] holding x (1-based I).
  int i = 1;
  while (i < n - 1 && !(x >= xs[static_cast<size_t>(i) - 1] && x <= xs[static_cast<size_t>(i)])) ++i;
  if (x == xs[static_cast<size_t>(i) - 1]) return exact(i - 1);
  if (x == xs[static_cast<size_t>(i)]) return exact(i);
  // Fewer than four points: FIND's label 50, a line (docs/method.md).
  if (n < 4) return linear(xs, i - 1, x);
  int first;  // 1-based I of the four points I..I+3
  if (i <= 2) first = 1;
  else if (i >= n - 1) first = n - 3;
  else first = i - 1;
  return cubic(xs, first - 1, x);
}

Stencil look_stencil(const std::vector<double>& xs, double x) {
  const int n = static_cast<int>(xs.size());
  if (std::isnan(x)) return not_a_number();
  // DO 10 I=1,NX: IF(XA-XC(I)) 11,20,10
  for (int i = 1; i <= n; ++i) {
    const double xi = xs[static_cast<size_t>(i) - 1];
    if (x == xi) return exact(i - 1);
    if (x < xi) {
      if (i < 2) return linear(xs, 0, x);  // below the table
      int c = (i == 2) ? 3 : i;
      if (c >= n) c = n - 1;
      return cubic(xs, c - 3, x);  // points c-2 .. c+1, 1-based
    }
  }
  return linear(xs, n - 2, x);  // above the table
}

void check_breakpoints(const std::vector<double>& xs, size_t min_points, const std::string& field) {
  if (xs.size() < min_points)
    throw InvalidInput(field, "must have at least " + std::to_string(min_points) + " values");
  for (size_t i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i])) throw InvalidInput(field + "/" + std::to_string(i), "must be a finite number");
    if (i > 0 && !(xs[i] > xs[i - 1]))
      throw InvalidInput(field + "/" + std::to_string(i), "breakpoints must be strictly increasing");
  }
}

void check_values(const std::vector<double>& values, size_t size, const std::string& field) {
  if (values.size() != size)
    throw InvalidInput(field, "must have " + std::to_string(size) + " values, has " +
                                  std::to_string(values.size()));
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) throw InvalidInput(field + "/" + std::to_string(i), "must be a finite number");
  }
}

Table1D::Table1D(std::vector<double> x, std::vector<double> y, const std::string& name)
    : x_(std::move(x)), y_(std::move(y)) {
  check_breakpoints(x_, 2, name + "/x");
  check_values(y_, x_.size(), name + "/y");
}

AeroTable::AeroTable(std::vector<double> alpha_deg, std::vector<double> thrust_coefficient,
                     std::vector<double> flap_deg, std::vector<double> cl, std::vector<double> cd)
    : alpha_(std::move(alpha_deg)), ct_(std::move(thrust_coefficient)), flap_(std::move(flap_deg)),
      cl_(std::move(cl)), cd_(std::move(cd)) {
  check_breakpoints(alpha_, 4, "alpha_deg");
  check_breakpoints(ct_, 4, "thrust_coefficient");
  check_breakpoints(flap_, 4, "flap_deg");
  const size_t cells = alpha_.size() * ct_.size() * flap_.size();
  check_values(cl_, cells, "lift_coefficient");
  check_values(cd_, cells, "drag_coefficient");
}

LiftDrag AeroTable::lookup(double alpha_deg, double thrust_coefficient, const Stencil& flap) const {
  const Stencil a = look_stencil(alpha_, alpha_deg);
  const Stencil c = look_stencil(ct_, thrust_coefficient);
  const size_t nx = alpha_.size(), ny = ct_.size();
  // LOOK's order: alpha innermost, then flap, then thrust coefficient.
  LiftDrag out;
  for (int j = 0; j < c.count; ++j) {
    double cl_j = 0.0, cd_j = 0.0;
    for (int k = 0; k < flap.count; ++k) {
      const size_t base = nx * (static_cast<size_t>(c.first + j) + ny * static_cast<size_t>(flap.first + k));
      const double cl_k = a.apply(cl_.data() + base);
      const double cd_k = a.apply(cd_.data() + base);
      cl_j += flap.weight[static_cast<size_t>(k)] * cl_k;
      cd_j += flap.weight[static_cast<size_t>(k)] * cd_k;
    }
    out.cl += c.weight[static_cast<size_t>(j)] * cl_j;
    out.cd += c.weight[static_cast<size_t>(j)] * cd_j;
  }
  return out;
}

}  // namespace milstol
