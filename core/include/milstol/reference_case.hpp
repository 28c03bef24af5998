#pragma once
// The report's sample case (AFFDL-TR-73-21 Vol III Book 2, Table 4-7, with the
// two values its output corrects: docs/method.md, "Deck values the output corrects"):
// a GE 13-F28 four-engine externally blown flap transport at 135,000 lb on a
// 2,500 ft runway, MIL-STD-210A hot day.
#include "milstol/aircraft.hpp"
#include "milstol/conditions.hpp"

namespace milstol::reference {

AircraftDefinition sample_aircraft();
Conditions sample_conditions();
TakeoffRules sample_takeoff_rules();
LandingRules sample_landing_rules();

}  // namespace milstol::reference
