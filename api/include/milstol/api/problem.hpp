#pragma once
// An RFC 9457 problem: what the client sent wrong (or what is missing), with
// the JSON pointer of the offending field where there is one.
#include <stdexcept>
#include <string>

namespace milstol::api {

struct Problem : std::runtime_error {
  Problem(int status_code, std::string type_slug, std::string title_text, std::string detail_text,
          std::string json_pointer = {})
      : std::runtime_error(detail_text),
        status(status_code),
        type(std::move(type_slug)),
        title(std::move(title_text)),
        detail(std::move(detail_text)),
        pointer(std::move(json_pointer)) {}

  int status;
  std::string type;     // a slug; the body's "type" is urn:milstol:problem:<slug> (docs/troubleshooting.md)
  std::string title;
  std::string detail;
  std::string pointer;  // "/conditions/weight_lb", empty when not about a field
  int line = 0;         // the input deck's line, for deck errors
};

// "/conditions/weight_lb: must be > 0"
Problem invalid_field(const std::string& pointer, const std::string& rule);

}  // namespace milstol::api
