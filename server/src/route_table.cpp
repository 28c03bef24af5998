#include "route_table.hpp"

#include <httplib.h>

#include <algorithm>
#include <regex>

#include "chart_format.hpp"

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
  return x.state.asset(c.request.path == "/" ? "/index.html" : c.request.path);
}

Response list_aircraft(RouteContext& x, const Call&) { return x.service.list_aircraft(); }
Response get_aircraft(RouteContext& x, const Call& c) {
  return x.service.get_aircraft(c.id, c.request.get_header_value("If-None-Match"));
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

}  // namespace

const std::vector<Route>& route_table() {
  static const std::vector<Route> table = {
      {"GET", "/healthz", BodyKind::none, healthz},
      {"GET", "/readyz", BodyKind::none, readyz},
      {"GET", "/metrics", BodyKind::none, metrics},
      {"GET", "/", BodyKind::none, asset},
      {"GET", "/openapi.yaml", BodyKind::none, asset},
      {"GET", "/{asset}", BodyKind::none, asset},
      {"GET", "/v1/aircraft", BodyKind::none, list_aircraft},
      {"POST", "/v1/aircraft", BodyKind::json, post_aircraft},
      {"GET", "/v1/aircraft/{id}", BodyKind::none, get_aircraft},
      {"POST", "/v1/takeoff", BodyKind::json, takeoff, "/v1/aircraft/{id}/takeoff"},
      {"POST", "/v1/landing", BodyKind::json, landing, "/v1/aircraft/{id}/landing"},
      {"POST", "/v1/performance/matrix", BodyKind::json, matrix, "/v1/aircraft/{id}/matrix"},
      {"POST", "/v1/takeoff/weight-limit", BodyKind::json, takeoff_weight_limit,
       "/v1/aircraft/{id}/takeoff/weight-limit"},
      {"POST", "/v1/landing/weight-limit", BodyKind::json, landing_weight_limit,
       "/v1/aircraft/{id}/landing/weight-limit"},
      {"POST", "/v1/takeoff/sensitivities", BodyKind::json, takeoff_sensitivities,
       "/v1/aircraft/{id}/takeoff/sensitivities"},
      {"POST", "/v1/landing/sensitivities", BodyKind::json, landing_sensitivities,
       "/v1/aircraft/{id}/landing/sensitivities"},
      {"POST", "/v1/charts", BodyKind::json, charts, "/v1/aircraft/{id}/charts"},
      {"POST", "/v1/decks", BodyKind::deck, deck},
  };
  return table;
}

std::vector<RouteEntry> expanded_routes() {
  std::vector<RouteEntry> out;
  for (const Route& r : route_table()) {
    const bool id_in_path = std::string_view(r.path).find("{id}") != std::string_view::npos;
    out.push_back({r.method, r.path, r.body, r.handler, id_in_path});
    if (r.by_id_path) out.push_back({r.method, r.by_id_path, r.body, r.handler, true});
  }
  return out;
}

std::string route_regex(std::string_view path_template) {
  std::string out;
  for (size_t i = 0; i < path_template.size(); ++i) {
    const char c = path_template[i];
    if (c == '{') {
      i = path_template.find('}', i);
      out += "([^/]+)";
    } else if (std::string_view(".+*?^$()[]|\\").find(c) != std::string_view::npos) {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

PathMatch match_path(const std::string& path) {
  struct Compiled {
    std::string path_template;
    std::regex pattern;
    std::string allow;
  };
  // Built once, read-only afterwards: one pattern per path with the methods
  // of every route there.
  static const std::vector<Compiled> compiled = [] {
    std::vector<Compiled> list;
    for (const RouteEntry& e : expanded_routes()) {
      auto it = std::find_if(list.begin(), list.end(), [&](const Compiled& c) { return c.path_template == e.path; });
      if (it == list.end()) {
        list.push_back({e.path, std::regex(route_regex(e.path)), ""});
        it = list.end() - 1;
      }
      const std::string methods = e.method == "GET" ? "GET, HEAD" : e.method;
      it->allow = it->allow.empty() ? methods : it->allow + ", " + methods;
    }
    return list;
  }();
  // Literal paths win over templates ("/openapi.yaml" before "/{asset}").
  const Compiled* best = nullptr;
  for (const Compiled& c : compiled) {
    if (!std::regex_match(path, c.pattern)) continue;
    const bool literal = c.path_template.find('{') == std::string::npos;
    if (!best || literal) best = &c;
    if (literal) break;
  }
  if (!best) return {};
  return {best->path_template, best->allow};
}

}  // namespace milstol::server
