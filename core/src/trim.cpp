#include "trim.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace milstol::detail {

Trim::Step Trim::step(int n, const double* a, double* v, const double* perturbation,
                      const double* tolerance) {
  if (stage_ <= 0) {
    bool within = true;
    for (int i = 0; i < n; ++i) within = within && std::abs(a[i]) <= tolerance[i];
    if (within) {
      stage_ = n + 1;
      return Step::converged;
    }
    stage_ = 1;
    for (int i = 0; i < n; ++i) d_[i][0] = -a[i];
    v[0] += perturbation[0];
    return Step::evaluate_again;
  }
  const int k = stage_;
  for (int i = 0; i < n; ++i) d_[i][k] = (a[i] + d_[i][0]) / perturbation[k - 1];
  v[k - 1] -= perturbation[k - 1];
  if (k < n) {
    stage_ = k + 1;
    v[k] += perturbation[k];
    return Step::evaluate_again;
  }
  // Solve sum_j dA_i/dV_j * dV_j = -A_i (SMLT2).
  if (n == 1) {
    const double dv = d_[0][0] / d_[0][1];
    if (d_[0][1] == 0.0 || !std::isfinite(dv)) return Step::singular;
    v[0] += dv;
  } else {
    Eigen::Matrix2d jacobian;
    jacobian << d_[0][1], d_[0][2], d_[1][1], d_[1][2];
    const Eigen::Vector2d rhs(d_[0][0], d_[1][0]);
    Eigen::FullPivLU<Eigen::Matrix2d> lu(jacobian);
    lu.setThreshold(0.0);  // SMLT2 gave up only on an exactly zero column
    if (!lu.isInvertible()) return Step::singular;
    const Eigen::Vector2d dv = lu.solve(rhs);
    if (!dv.allFinite()) return Step::singular;
    v[0] += dv(0);
    v[1] += dv(1);
  }
  stage_ = 0;
  return Step::evaluate_again;
}

}  // namespace milstol::detail
