#include "milstol/tables.hpp"

#include <cmath>
#include <limits>

#include "milstol/errors.hpp"

namespace milstol {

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
    throw InvalidInput(field, "must have " + std::to_string(size) + " values, has " + std::to_string(values.size()));
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) throw InvalidInput(field + "/" + std::to_string(i), "must be a finite number");
  }
}

Axis::Axis(std::vector<double> x, size_t min_points, const std::string& field) : x_(std::move(x)) {
  check_breakpoints(x_, min_points, field);
  for (size_t first = 0; first + 4 <= x_.size(); ++first) {
    std::array<double, 4> inverse{};
    for (size_t i = 0; i < 4; ++i) {
      double denominator = 1.0;
      for (size_t j = 0; j < 4; ++j)
        if (j != i) denominator *= x_[first + i] - x_[first + j];
      inverse[i] = 1.0 / denominator;
    }
    inverse_denominator_.push_back(inverse);
  }
}

// On an axis of four or more points every stencil is a window of four, the
// unused points weighing zero; on a shorter axis it holds only its points.
Stencil Axis::exact(int index) const {
  Stencil s;
  const int n = static_cast<int>(x_.size());
  if (n >= 4) {
    s.first = std::min(index, n - 4);
    s.count = 4;
    s.weight[static_cast<size_t>(index - s.first)] = 1.0;
  } else {
    s.first = index;
    s.count = 1;
    s.weight[0] = 1.0;
  }
  return s;
}

// ALIN on the interval [first, first + 1].
Stencil Axis::linear(int first, double x) const {
  Stencil s;
  const int n = static_cast<int>(x_.size());
  const double x0 = x_[static_cast<size_t>(first)], x1 = x_[static_cast<size_t>(first) + 1];
  const double t = (x - x0) / (x1 - x0);
  s.first = n >= 4 ? std::min(first, n - 4) : first;
  s.count = n >= 4 ? 4 : 2;
  s.weight[static_cast<size_t>(first - s.first)] = 1.0 - t;
  s.weight[static_cast<size_t>(first - s.first) + 1] = t;
  return s;
}

// The cubic through points first..first+3 (LAGRA, INTP2), as Lagrange weights.
Stencil Axis::cubic(int first, double x) const {
  const double* p = x_.data() + first;
  const std::array<double, 4>& inverse = inverse_denominator_[static_cast<size_t>(first)];
  const double d0 = x - p[0], d1 = x - p[1], d2 = x - p[2], d3 = x - p[3];
  Stencil s;
  s.first = first;
  s.count = 4;
  s.weight = {d1 * d2 * d3 * inverse[0], d0 * d2 * d3 * inverse[1], d0 * d1 * d3 * inverse[2],
              d0 * d1 * d2 * inverse[3]};
  return s;
}

namespace {

Stencil not_a_number() {
  Stencil s;
  s.count = 1;
  s.weight[0] = std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace

Stencil Axis::find(double x) const {
  const int n = static_cast<int>(x_.size());
  if (std::isnan(x)) return not_a_number();
  if (x < x_.front()) return linear(0, x);
  if (x > x_.back()) return linear(n - 2, x);
  // DO 10: the first interval [XC(I), XC(I+1)] holding x (1-based I). With
  // x within the table that is the first I whose upper end is not below x.
  int i = 1;
  while (x > x_[static_cast<size_t>(i)]) ++i;
  if (x == x_[static_cast<size_t>(i) - 1]) return exact(i - 1);
  if (x == x_[static_cast<size_t>(i)]) return exact(i);
  // Fewer than four points: FIND's label 50, a line (docs/method.md).
  if (n < 4) return linear(i - 1, x);
  int first;  // 1-based I of the four points I..I+3
  if (i <= 2) first = 1;
  else if (i >= n - 1) first = n - 3;
  else first = i - 1;
  return cubic(first - 1, x);
}

Stencil Axis::look(double x) const {
  const int n = static_cast<int>(x_.size());
  if (std::isnan(x)) return not_a_number();
  // DO 10 I=1,NX: IF(XA-XC(I)) 11,20,10
  for (int i = 1; i <= n; ++i) {
    const double xi = x_[static_cast<size_t>(i) - 1];
    if (x == xi) return exact(i - 1);
    if (x < xi) {
      if (i < 2) return linear(0, x);  // below the table
      int c = (i == 2) ? 3 : i;
      if (c >= n) c = n - 1;
      return cubic(c - 3, x);  // points c-2 .. c+1, 1-based
    }
  }
  return linear(n - 2, x);  // above the table
}

Table1D::Table1D(std::vector<double> x, std::vector<double> y, const std::string& name)
    : x_(std::move(x), 2, name + "/x"), y_(std::move(y)) {
  check_values(y_, x_.values().size(), name + "/y");
}

AeroTable::AeroTable(std::vector<double> alpha_deg, std::vector<double> thrust_coefficient,
                     std::vector<double> flap_deg, std::vector<double> cl, std::vector<double> cd)
    : alpha_(std::move(alpha_deg), 4, "alpha_deg"),
      ct_(std::move(thrust_coefficient), 4, "thrust_coefficient"),
      flap_(std::move(flap_deg), 4, "flap_deg") {
  const size_t cells = alpha_.values().size() * ct_.values().size() * flap_.values().size();
  check_values(cl, cells, "lift_coefficient");
  check_values(cd, cells, "drag_coefficient");
  cells_.reserve(cells);
  for (size_t i = 0; i < cells; ++i) cells_.push_back({cl[i], cd[i]});
}

LiftDrag AeroTable::lookup(double alpha_deg, double thrust_coefficient, const Stencil& flap) const {
  const Stencil a = alpha_.look(alpha_deg);
  const Stencil c = ct_.look(thrust_coefficient);
  if (a.count != 4 || c.count != 4 || flap.count != 4) {  // a NaN argument
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return across_thrust_coefficient(c, rows(a, c, flap));
}

// LOOK's order: alpha innermost, then flap, then thrust coefficient.
AeroTable::Rows AeroTable::rows(const Stencil& a, const Stencil& c, const Stencil& flap) const {
  const size_t nx = alpha_.values().size(), ny = ct_.values().size();
  Rows out{};
  for (size_t j = 0; j < 4; ++j) {
    for (size_t k = 0; k < 4; ++k) {
      const LiftDrag* row = cells_.data() + static_cast<size_t>(a.first) +
                            nx * (static_cast<size_t>(c.first) + j + ny * (static_cast<size_t>(flap.first) + k));
      const double cl_k = a.weight[0] * row[0].cl + a.weight[1] * row[1].cl + a.weight[2] * row[2].cl +
                          a.weight[3] * row[3].cl;
      const double cd_k = a.weight[0] * row[0].cd + a.weight[1] * row[1].cd + a.weight[2] * row[2].cd +
                          a.weight[3] * row[3].cd;
      out[j].cl += flap.weight[k] * cl_k;
      out[j].cd += flap.weight[k] * cd_k;
    }
  }
  return out;
}

}  // namespace milstol
