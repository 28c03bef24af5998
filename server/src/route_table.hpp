#pragma once
// Every route the server answers, in one list: it drives the routing, the
// 404/405 answers with their Allow header, and the metrics labels, and a
// test holds it against the paths and methods of openapi.yaml both ways.
#include <string>
#include <string_view>
#include <vector>

#include "http_request.hpp"
#include "milstol/api/service.hpp"

namespace milstol::server {

// What a route's body is: none, JSON (application/json or +json), or an
// original MILSTOL input deck as text.
enum class BodyKind { none, json, deck };

// What a handler is given: the request, its body, the {id} of the path.
struct Call {
  const HttpRequest& request;
  std::string_view body;
  std::string id;
};

// What handlers reach besides the service: the server's own state.
class ServerState {
 public:
  virtual ~ServerState() = default;
  virtual bool draining() const = 0;
  virtual std::string metrics_text() const = 0;
  // The embedded file served at `path` ("/app.js"), or a 404 problem.
  virtual api::Response asset(const std::string& path) const = 0;
};

struct RouteContext {
  api::Service& service;
  const ServerState& state;
};

using RouteHandler = api::Response (*)(RouteContext&, const Call&);

// Which workers take a route's requests: one run each (quick), or many runs
// each (grid: a matrix, a deck, charts, weight limits, sensitivities, a TOLD
// card's speeds). Each lane has workers of its own, so quick requests never
// wait behind grids.
enum class Lane { quick, grid };

struct Route {
  const char* method;  // GET (which also answers HEAD) or POST
  const char* path;    // an OpenAPI path template: /v1/aircraft/{id}
  BodyKind body;
  RouteHandler handler;
  // The same handler under /v1/aircraft/{id}/... (so that a balancer hashing
  // on the path's id sends it where the aircraft is), or nullptr.
  const char* by_id_path = nullptr;
  Lane lane = Lane::quick;
};

// The routes, by-id twins not expanded. Health, readiness and metrics come
// first: they are answered on the connection front's own thread.
const std::vector<Route>& route_table();

// One entry per (method, path): the table with every by-id twin expanded.
struct RouteEntry {
  std::string method, path;
  BodyKind body;
  RouteHandler handler;
  bool by_id;  // the {id} is the aircraft's, taken from the path
  Lane lane;
};
std::vector<RouteEntry> expanded_routes();

// What a path matches: its template, the methods allowed there ("GET, HEAD",
// "POST", "GET, HEAD, POST"), the segment its {...} stands for, and the route
// of each method. No template: no route there. Segment by segment, literal
// templates before those with a {...} ("/openapi.yaml" before "/{asset}").
struct PathMatch {
  std::string path_template;
  std::string allow;
  std::string id;
  const RouteEntry* get = nullptr;
  const RouteEntry* post = nullptr;
};
PathMatch match_path(std::string_view path);
// The lane of a request, from its method and its path as sent: grid when it
// goes to a grid route, else quick (unrouted requests too).
Lane lane_of(std::string_view method, std::string_view path);

}  // namespace milstol::server
