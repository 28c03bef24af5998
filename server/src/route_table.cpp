#include "route_table.hpp"

#include <algorithm>

#include "response_format.hpp"
#include "milstol/api/field_schema.hpp"
#include "milstol/api/text.hpp"

namespace milstol::server {
namespace {

using api::Response;

Response healthz(RouteContext&, const Call&) { return {200, "application/json", R"({"status":"ok"})", {}}; }

Response readyz(RouteContext& x, const Call&) {
  if (x.state.draining()) return {503, "application/json", R"({"status":"draining"})", {}};
  return {200, "application/json", R"({"status":"ready"})", {}};
}

Response metrics(RouteContext& x, const Call&) {
  return {200, "text/plain; version=0.0.4", x.state.metrics_text(), {}};
}

Response asset(RouteContext& x, const Call& c) {
  return x.state.asset(c.request.path() == "/" ? "/index.html" : c.request.path());
}

Response field_schema(RouteContext&, const Call&) {
  Response r{200, "application/json", api::dump_text(api::field_schema()), {}};
  r.headers.emplace_back("Cache-Control", "no-cache");
  return r;
}

Response list_aircraft(RouteContext& x, const Call&) { return x.service.list_aircraft(); }
Response get_aircraft(RouteContext& x, const Call& c) {
  return x.service.get_aircraft(c.id, c.request.header("If-None-Match"));
}
Response post_aircraft(RouteContext& x, const Call& c) { return x.service.post_aircraft(c.body); }
Response takeoff(RouteContext& x, const Call& c) { return x.service.takeoff(c.body, c.id); }
Response landing(RouteContext& x, const Call& c) { return x.service.landing(c.body, c.id); }
Response matrix(RouteContext& x, const Call& c) { return x.service.matrix(c.body, c.id); }
Response deck(RouteContext& x, const Call& c) { return x.service.deck(c.body); }
Response takeoff_weight_limit(RouteContext& x, const Call& c) { return x.service.takeoff_weight_limit(c.body, c.id); }
Response landing_weight_limit(RouteContext& x, const Call& c) { return x.service.landing_weight_limit(c.body, c.id); }
Response takeoff_sensitivities(RouteContext& x, const Call& c) {
  return x.service.takeoff_sensitivities(c.body, c.id);
}
Response landing_sensitivities(RouteContext& x, const Call& c) {
  return x.service.landing_sensitivities(c.body, c.id);
}
Response charts(RouteContext& x, const Call& c) { return x.service.charts(c.body, c.id, chart_format(c.request)); }
Response told(RouteContext& x, const Call& c) { return x.service.told(c.body, c.id, told_format(c.request)); }
Response told_weight_limit(RouteContext& x, const Call& c) { return x.service.told_weight_limit(c.body, c.id); }

}  // namespace

const std::vector<Route>& route_table() {
  static const std::vector<Route> table = {
      {"GET", "/healthz", BodyKind::none, healthz},
      {"GET", "/readyz", BodyKind::none, readyz},
      {"GET", "/metrics", BodyKind::none, metrics},
      {"GET", "/", BodyKind::none, asset},
      {"GET", "/openapi.yaml", BodyKind::none, asset},
      {"GET", "/{asset}", BodyKind::none, asset},
      {"GET", "/v1/schema/fields", BodyKind::none, field_schema},
      {"GET", "/v1/aircraft", BodyKind::none, list_aircraft},
      {"POST", "/v1/aircraft", BodyKind::json, post_aircraft},
      {"GET", "/v1/aircraft/{id}", BodyKind::none, get_aircraft},
      {"POST", "/v1/takeoff", BodyKind::json, takeoff, "/v1/aircraft/{id}/takeoff"},
      {"POST", "/v1/landing", BodyKind::json, landing, "/v1/aircraft/{id}/landing"},
      {"POST", "/v1/performance/matrix", BodyKind::json, matrix, "/v1/aircraft/{id}/matrix", Lane::grid},
      {"POST", "/v1/takeoff/weight-limit", BodyKind::json, takeoff_weight_limit,
       "/v1/aircraft/{id}/takeoff/weight-limit", Lane::grid},
      {"POST", "/v1/landing/weight-limit", BodyKind::json, landing_weight_limit,
       "/v1/aircraft/{id}/landing/weight-limit", Lane::grid},
      {"POST", "/v1/takeoff/sensitivities", BodyKind::json, takeoff_sensitivities,
       "/v1/aircraft/{id}/takeoff/sensitivities", Lane::grid},
      {"POST", "/v1/landing/sensitivities", BodyKind::json, landing_sensitivities,
       "/v1/aircraft/{id}/landing/sensitivities", Lane::grid},
      {"POST", "/v1/charts", BodyKind::json, charts, "/v1/aircraft/{id}/charts", Lane::grid},
      {"POST", "/v1/told", BodyKind::json, told, "/v1/aircraft/{id}/told", Lane::grid},
      {"POST", "/v1/told/weight-limit", BodyKind::json, told_weight_limit, "/v1/aircraft/{id}/told/weight-limit",
       Lane::grid},
      {"POST", "/v1/decks", BodyKind::deck, deck, nullptr, Lane::grid},
  };
  return table;
}

std::vector<RouteEntry> expanded_routes() {
  std::vector<RouteEntry> out;
  for (const Route& r : route_table()) {
    const bool id_in_path = std::string_view(r.path).find("{id}") != std::string_view::npos;
    out.push_back({r.method, r.path, r.body, r.handler, id_in_path, r.lane});
    if (r.by_id_path) out.push_back({r.method, r.by_id_path, r.body, r.handler, true, r.lane});
  }
  return out;
}

namespace {

std::vector<std::string_view> segments_of(std::string_view path) {
  std::vector<std::string_view> out;
  size_t start = 1;  // after the leading "/"
  while (start <= path.size()) {
    size_t end = path.find('/', start);
    if (end == std::string_view::npos) end = path.size();
    out.push_back(path.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

bool is_parameter(std::string_view segment) { return !segment.empty() && segment.front() == '{'; }

struct CompiledPath {
  std::string path_template;
  std::vector<std::string> segments;
  bool literal;
  std::string allow;
  const RouteEntry* get = nullptr;
  const RouteEntry* post = nullptr;
};

// Built once from the table, read-only afterwards.
const std::vector<CompiledPath>& compiled_paths() {
  static const std::vector<RouteEntry> entries = expanded_routes();
  static const std::vector<CompiledPath> paths = [] {
    std::vector<CompiledPath> list;
    for (const RouteEntry& e : entries) {
      auto it = std::find_if(list.begin(), list.end(), [&](const CompiledPath& c) { return c.path_template == e.path; });
      if (it == list.end()) {
        CompiledPath c{e.path, {}, e.path.find('{') == std::string::npos, "", nullptr, nullptr};
        for (std::string_view s : segments_of(e.path)) c.segments.emplace_back(s);
        list.push_back(std::move(c));
        it = list.end() - 1;
      }
      (e.method == "GET" ? it->get : it->post) = &e;
      const std::string methods = e.method == "GET" ? "GET, HEAD" : e.method;
      it->allow = it->allow.empty() ? methods : it->allow + ", " + methods;
    }
    std::stable_partition(list.begin(), list.end(), [](const CompiledPath& c) { return c.literal; });
    return list;
  }();
  return paths;
}

}  // namespace

PathMatch match_path(std::string_view path) {
  if (path.empty() || path.front() != '/') return {};
  const std::vector<std::string_view> segments = segments_of(path);
  for (const CompiledPath& c : compiled_paths()) {
    if (c.segments.size() != segments.size()) continue;
    std::string_view id;
    bool matches = true;
    for (size_t i = 0; i < segments.size() && matches; ++i) {
      if (is_parameter(c.segments[i])) {
        matches = !segments[i].empty();
        id = segments[i];
      } else {
        matches = c.segments[i] == segments[i];
      }
    }
    if (matches) return {c.path_template, c.allow, std::string(id), c.get, c.post};
  }
  return {};
}

Lane lane_of(std::string_view method, std::string_view path) {
  if (method != "POST") return Lane::quick;
  const PathMatch match = match_path(path);
  return match.post ? match.post->lane : Lane::quick;
}

}  // namespace milstol::server
