#pragma once
// The values a deck has set, as the core's types: what a run of the deck
// takes at the point EXSEQ asks for it.
#include <string>

#include "milstol/aircraft.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/conditions.hpp"
#include "namelists.hpp"

namespace milstol::deck {

AtmosphereSpec atmosphere_from(const VariableStore& s);
TakeoffRules takeoff_rules_from(const VariableStore& s);
LandingRules landing_rules_from(const VariableStore& s);
// JFIG never given stays 0, which the core's validate() refuses.
AircraftDefinition aircraft_from(const VariableStore& s, const std::string& name);

}  // namespace milstol::deck
