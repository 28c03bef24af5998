#pragma once
// Seeded random but physical cases on the sample aircraft, shared by the
// property, analysis and converged-mode tests.
#include <cstdint>
#include <random>

#include "milstol/conditions.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/results.hpp"

namespace milstol::fixtures {

// Uniform in [lo, hi) from mt19937's own output, the same on every platform.
class Draw {
 public:
  explicit Draw(uint32_t seed) : rng_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * (rng_() / 4294967296.0); }

 private:
  std::mt19937 rng_;
};

inline Conditions random_conditions(Draw& d) {
  Conditions c;
  c.weight_lb = d(105000, 150000);
  c.runway_altitude_ft = d(0, 8000);
  c.headwind_kt = d(0, 20);
  c.atmosphere = {DayType::user_temperature, d(40, 110)};
  return c;
}

inline bool balanced(const TakeoffResult& r) {
  return r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg;
}

// With VMCA out of the way the liftoff speed follows the stall speed, which
// scales with density as a real aircraft's does. Under the sample's VMCA (a
// true airspeed, and thrust tables that do not lapse) thinner air only
// removes drag: docs/method.md, "What the 1973 model leaves out".
inline TakeoffRules stall_set_liftoff_rules() {
  TakeoffRules r = reference::sample_takeoff_rules();
  r.vmca_kt = 0;
  r.vmcg_kt = 40;
  return r;
}

}  // namespace milstol::fixtures
