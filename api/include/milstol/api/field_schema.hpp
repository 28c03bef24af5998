#pragma once
// The field lists (milstol/input_fields.hpp) as JSON, for clients that build
// forms from them (the web page) and for the test that holds openapi.yaml
// against them: GET /v1/schema/fields.
#include <nlohmann/json.hpp>

namespace milstol::api {

// {"conditions": [field, ...], "atmosphere": [...], "takeoff_rules": [...],
//  "landing_rules": [...], "accuracy": [...], "aircraft": [...],
//  "alpha_limits": [...], "coefficient_increment": [...], "propulsion": [...]},
// each field {"name", "label", "unit", "listing", "type": "number" or
// "string", "required", "default", and "minimum" / "exclusiveMinimum",
// "maximum" / "exclusiveMaximum", "multipleOf" for numbers, "enum" for
// choices}: the JSON Schema keywords openapi.yaml uses for the same rule.
nlohmann::json field_schema();

}  // namespace milstol::api
