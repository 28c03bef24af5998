#pragma once
// TRIM: drives up to two accelerations to zero by varying as many independent
// variables, perturbing each in turn for a finite-difference Jacobian and then
// taking a Newton step (SMLT2's solution, here Eigen's).
#include <array>

namespace milstol::detail {

inline constexpr int max_trim_unknowns = 2;

class Trim {
 public:
  enum class Step { converged, evaluate_again, singular };

  // One call per evaluation of the accelerations `a` at the current `v`;
  // `v` is moved to the next point to evaluate. The listing's K is `stage_`.
  Step step(int n, const double* a, double* v, const double* perturbation, const double* tolerance);

 private:
  int stage_ = -1;  // <= 0: check and start; 1..n: perturbing variable k
  std::array<std::array<double, max_trim_unknowns + 1>, max_trim_unknowns> d_{};  // D(I, 1..N+1)
};

}  // namespace milstol::detail
