#pragma once
// A takeoff's or a landing's result as the JSON text the service answers
// with, written straight from the result (to_json of a result parses it).
#include <string>

#include "milstol/api/wire.hpp"
#include "milstol/results.hpp"

namespace milstol::api {

std::string result_text(const TakeoffResult& r, const HistoryOptions& history);
std::string result_text(const LandingResult& r, const HistoryOptions& history);

}  // namespace milstol::api
