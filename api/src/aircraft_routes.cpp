// The aircraft resource: POST /v1/aircraft, GET /v1/aircraft/{id}, GET /v1/aircraft.
#include "milstol/api/service.hpp"

#include <string_view>

#include "milstol/api/hashing.hpp"
#include "milstol/api/wire.hpp"
#include "responses.hpp"
#include "service_state.hpp"

namespace milstol::api {
namespace {

// If-None-Match: "*" or a comma-separated list of entity tags, compared
// weakly (W/"x" matches "x").
bool etag_matches(std::string_view header, const std::string& id) {
  size_t start = 0;
  while (start < header.size()) {
    size_t end = header.find(',', start);
    if (end == std::string_view::npos) end = header.size();
    std::string_view tag = header.substr(start, end - start);
    while (!tag.empty() && tag.front() == ' ') tag.remove_prefix(1);
    while (!tag.empty() && tag.back() == ' ') tag.remove_suffix(1);
    if (tag.substr(0, 2) == "W/") tag.remove_prefix(2);
    if (tag == "*" || tag == "\"" + id + "\"" || tag == id) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

Response Service::post_aircraft(std::string_view body) {
  const json j = parse_request_body(body, state_->body_limits());
  bool created = false;
  const auto stored = state_->aircraft.store(parse_aircraft(j, ""), "", &created);
  // Larger than the whole store: it was not kept, and its id would be
  // unknown on the next request. (Being evicted later by other aircraft is
  // the normal 404 case.)
  const size_t capacity_bytes = state_->config.aircraft_cache_bytes;
  if (!stored->builtin && footprint_bytes(*stored) > capacity_bytes)
    throw Problem(507, "store-too-small", "The aircraft store cannot hold this definition",
                  "the definition needs about " + std::to_string(footprint_bytes(*stored)) +
                      " bytes; this replica's aircraft store holds " + std::to_string(capacity_bytes) +
                      " (MILSTOL_AIRCRAFT_CACHE_BYTES): send it inline with each request instead");
  Response r = json_response(created ? 201 : 200, json{{"id", stored->id},
                                                       {"created", created},
                                                       {"href", "/v1/aircraft/" + stored->id}});
  r.headers.emplace_back("Location", "/v1/aircraft/" + stored->id);
  r.headers.emplace_back("ETag", "\"" + stored->id + "\"");
  return r;
}

Response Service::get_aircraft(const std::string& id, std::string_view if_none_match) {
  const auto stored = state_->aircraft.find(id);
  if (!stored) throw unknown_aircraft(id, "");
  const std::string etag = "\"" + stored->id + "\"";
  Response r;
  r.headers.emplace_back("ETag", etag);
  r.headers.emplace_back("Cache-Control", "public, max-age=31536000, immutable");
  if (etag_matches(if_none_match, stored->id)) {
    r.status = 304;
    r.content_type.clear();
    return r;
  }
  r.body = stored->canonical;
  return r;
}

Response Service::list_aircraft() const {
  json builtins = json::array();
  for (const auto& a : state_->aircraft.builtins()) {
    builtins.push_back({{"id", a->id},
                        {"content_id", aircraft_id(a->aircraft->definition())},
                        {"name", a->aircraft->definition().name},
                        {"href", "/v1/aircraft/" + a->id}});
  }
  json stored = json::array();
  for (const std::string& id : state_->aircraft.stored_ids()) stored.push_back(id);
  return json_response(200, json{{"builtin", builtins}, {"stored", stored}});
}

}  // namespace milstol::api
