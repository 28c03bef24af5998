#pragma once
// The report's sample case as a TOLD card is asked for it: the sample's
// conditions on a runway of a given TORA, and its takeoff and landing rules.
#include "milstol/told.hpp"

namespace milstol::fixtures {

Conditions sample_on_runway(double tora_ft);
ToldRules sample_told_rules();  // with the landing

}  // namespace milstol::fixtures
