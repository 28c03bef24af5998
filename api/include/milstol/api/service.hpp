#pragma once
// The service behind the HTTP routes, free of HTTP: each call takes a request
// body and returns the status, content type and body to send. Bad input is
// thrown as Problem; the caller turns it into problem+json.
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "milstol/aircraft.hpp"
#include "milstol/api/lru_cache.hpp"
#include "milstol/api/problem.hpp"

namespace milstol::api {

struct ServiceConfig {
  size_t aircraft_cache_bytes = 64u << 20;
  size_t result_cache_bytes = 64u << 20;
  size_t max_grid_cases = 2000;  // a chart's weight limit counts as chart_weight_limit_cases
  size_t max_json_depth = 32;
  size_t max_json_values = 262144;  // a body with more JSON values is refused (413)
  std::chrono::milliseconds compute_deadline{5000};
  unsigned matrix_threads = 0;  // 0: one per core
};

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
  // The body holds a result solved for this request, not found in the
  // result cache: no cache kept of earlier answers (the server's
  // compressed ones) can hold it.
  bool solved_now = false;

  // X-Cache: hit or miss, with solved_now to match.
  void say_cached(bool hit) {
    headers.emplace_back("X-Cache", hit ? "hit" : "miss");
    solved_now = !hit;
  }
};

// What POST /v1/charts answers: the JSON, or CSV with one row per curve
// point, or one row per curve with its weight limits.
enum class ChartFormat { json, csv_points, csv_weight_limits };

// What POST /v1/told answers: the card as JSON, or as fixed-width text.
enum class ToldFormat { json, text };

struct StoredAircraft {
  std::string id;
  std::string canonical;  // the canonical JSON, also what GET returns
  std::shared_ptr<const Aircraft> aircraft;
  bool builtin = false;
};

struct ServiceStats {
  LruCache<StoredAircraft>::Stats aircraft_cache;
  LruCache<std::string>::Stats result_cache;
  unsigned long long solves_takeoff, solves_landing, balance_iterations, stall_iterations, not_converged;
};

// What one weight limit of a chart counts in its max_grid_cases budget (a
// search takes about 20 runs, each about as long as a case).
inline constexpr size_t chart_weight_limit_cases = 30;

// What the routes share (the configuration, the stores, the counters):
// api/src/service_state.hpp.
struct ServiceState;

// One method per route; each resource's in a file of its own under api/src
// (aircraft_routes.cpp, solve_routes.cpp, grid_routes.cpp, deck_routes.cpp,
// analysis_routes.cpp, chart_routes.cpp, told_routes.cpp).
class Service {
 public:
  explicit Service(ServiceConfig config = {});

  Response post_aircraft(std::string_view body);
  Response get_aircraft(const std::string& id, std::string_view if_none_match);
  Response list_aircraft() const;
  Response takeoff(std::string_view body, const std::string& path_aircraft_id = {});
  Response landing(std::string_view body, const std::string& path_aircraft_id = {});
  Response matrix(std::string_view body, const std::string& path_aircraft_id = {});
  Response deck(std::string_view body);
  // The planner analyses: the heaviest weight the distance available takes,
  // how the field length moves with each condition, chart curves.
  Response takeoff_weight_limit(std::string_view body, const std::string& path_aircraft_id = {});
  Response landing_weight_limit(std::string_view body, const std::string& path_aircraft_id = {});
  Response takeoff_sensitivities(std::string_view body, const std::string& path_aircraft_id = {});
  Response landing_sensitivities(std::string_view body, const std::string& path_aircraft_id = {});
  Response charts(std::string_view body, const std::string& path_aircraft_id = {},
                  ChartFormat format = ChartFormat::json);
  // The military TOLD card for one weight on a declared runway, and the
  // heaviest weight whose card has a decision speed S1.
  Response told(std::string_view body, const std::string& path_aircraft_id = {}, ToldFormat format = ToldFormat::json);
  Response told_weight_limit(std::string_view body, const std::string& path_aircraft_id = {});

  ServiceStats stats() const;
  const ServiceConfig& config() const;

  static constexpr const char* sample_aircraft_id = "milstol-1973-sample";

 private:
  std::shared_ptr<ServiceState> state_;
};

Response problem_response(const Problem& p);

}  // namespace milstol::api
