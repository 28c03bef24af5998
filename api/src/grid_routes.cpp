// The matrix: POST /v1/performance/matrix (and /v1/aircraft/{id}/matrix),
// every case of a grid.
#include "milstol/api/service.hpp"

#include <string>

#include "case_results.hpp"
#include "grid_axes.hpp"
#include "grid_cases.hpp"
#include "milstol/api/wire.hpp"
#include "service_state.hpp"
#include "spliced_json.hpp"

namespace milstol::api {

Response Service::matrix(std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, state_->body_limits());
  ObjectReader r(j, "");
  const auto aircraft = state_->aircraft.resolve(r, path_id);
  const Grid g = read_grid_axes(r, HeadwindInput::axis);
  check_grid_size(g.size(), state_->config.max_grid_cases, "");
  validate_grid_axes(g, HeadwindInput::axis);
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  size_t hits = 0;
  json head{{"aircraft_id", aircraft->id}, {"accuracy", to_json(accuracy)}, {"count", g.size()}};
  if (g.takeoff) head["takeoff_rules"] = to_json(*g.takeoff);
  if (g.landing) head["landing_rules"] = to_json(*g.landing);
  const std::string cases = solve_grid(*state_, *aircraft, g, accuracy, state_->deadline(), state_->threads(), &hits);
  Response resp;
  resp.body = SplicedObject(head).add("cases", cases).finish();
  resp.headers.emplace_back("X-Cache-Hits", std::to_string(hits));
  return resp;
}

}  // namespace milstol::api
