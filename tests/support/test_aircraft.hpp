#pragma once
// Plausible aircraft built for tests, one per configuration the sample does
// not cover, and a simple one whose trim has an analytic answer.
#include "milstol/aircraft.hpp"
#include "milstol/conditions.hpp"

namespace milstol::fixtures {

// JFIG 1: mechanical flaps, thrust vectored 30 deg down; CL and CD carry no
// direct thrust.
AircraftDefinition mechanical_flap_aircraft();
// JFIG 3: internally blown flaps with slot thrust from cross-ducted engines.
AircraftDefinition internally_blown_aircraft();
// JFIG 1 with CL = 0.2 + 0.1 alpha_deg, CD = 0.1 everywhere, no thrust
// incidence: lift balance has a closed form.
AircraftDefinition linear_lift_aircraft();

TakeoffRules test_takeoff_rules();
LandingRules test_landing_rules();

}  // namespace milstol::fixtures
