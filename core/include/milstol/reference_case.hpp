#pragma once
// The report's sample case (Table 4-7, restored as ../shared/reference says):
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
