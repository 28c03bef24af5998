#pragma once
// The TOLD card as fixed-width text a crew can print (72 columns, plain
// ASCII but for the aircraft's name): the inputs it is for, the takeoff's
// decision speeds and distances, the landing, the warnings.
#include <nlohmann/json.hpp>
#include <string>

namespace milstol::api {

// `head`: the answer's inputs (conditions, takeoff_rules, ...); `card`: its
// "card" object, as POST /v1/told answers them in JSON.
std::string told_card_text(const nlohmann::json& head, const nlohmann::json& card, const std::string& aircraft_name);

}  // namespace milstol::api
