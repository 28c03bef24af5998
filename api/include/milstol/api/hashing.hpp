#pragma once
// Content hashes: the id of an aircraft is the SHA-256 of its canonical JSON
// (written from the typed structure, so key order, whitespace and 1 vs 1.0 in
// the request do not matter).
#include <string>
#include <string_view>

#include "milstol/aircraft.hpp"

namespace milstol::api {

std::string sha256_hex(std::string_view data);
std::string canonical_json(const AircraftDefinition& definition);
// 32 hex characters (128 bits) of the canonical form's SHA-256.
std::string aircraft_id(const AircraftDefinition& definition);

}  // namespace milstol::api
