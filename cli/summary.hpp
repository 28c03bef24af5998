#pragma once
// Plain-text summaries of the service's JSON results, in the report's words.
#include <nlohmann/json.hpp>
#include <string>

namespace milstol::cli {

std::string takeoff_summary(const nlohmann::json& result);
std::string landing_summary(const nlohmann::json& result);
// The time history as a table like the report's Tables 4-8 and 4-9.
std::string history_table(const nlohmann::json& history);

}  // namespace milstol::cli
