#pragma once
// A case's conditions as JSON text, written straight from the structure: the
// same bytes as dump_text(to_json(c)), without a json document for the
// numbers and the atmosphere every case has (what a grid writes once a case).
#include <string>

#include "milstol/atmosphere.hpp"
#include "milstol/conditions.hpp"

namespace milstol::api {

// dump_text(to_json(a)).
std::string atmosphere_text(const AtmosphereSpec& a);
// dump_text(to_json(c)).
std::string conditions_text(const Conditions& c);

}  // namespace milstol::api
