#include "told_sample.hpp"

#include "milstol/reference_case.hpp"

namespace milstol::fixtures {

Conditions sample_on_runway(double tora_ft) {
  Conditions c = reference::sample_conditions();
  c.runway = Runway{};
  c.runway->distances.takeoff_run_available_ft = tora_ft;
  return c;
}

ToldRules sample_told_rules() {
  ToldRules r;
  r.takeoff = reference::sample_takeoff_rules();
  r.landing = reference::sample_landing_rules();
  return r;
}

}  // namespace milstol::fixtures
