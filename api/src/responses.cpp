#include "responses.hpp"

#include "milstol/api/text.hpp"

namespace milstol::api {

Response json_response(int status, const nlohmann::json& body) {
  Response r;
  r.status = status;
  r.body = dump_text(body);
  return r;
}

Response problem_response(const Problem& p) {
  nlohmann::json body{{"type", "urn:milstol:problem:" + p.type},
                      {"title", p.title},
                      {"status", p.status},
                      {"detail", p.detail}};
  if (!p.pointer.empty()) body["pointer"] = p.pointer;
  if (p.line > 0) body["line"] = p.line;
  Response r;
  r.status = p.status;
  r.content_type = "application/problem+json";
  r.body = dump_text(body);
  return r;
}

}  // namespace milstol::api
