#include "metrics.hpp"

#include <sstream>

namespace milstol::server {

void Metrics::record(const std::string& route, const std::string& method, int status, double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[method + " " + route][status];
  Histogram& h = latency_[route];
  for (size_t i = 0; i < bucket_bounds_s.size(); ++i)
    if (seconds <= bucket_bounds_s[i]) ++h.buckets[i];
  ++h.count;
  h.sum_s += seconds;
}

std::string Metrics::render(const api::ServiceStats& s, const api::LruCache<std::string>::Stats& compression,
                            size_t in_flight, size_t connections, size_t body_bytes_in_flight) const {
  std::ostringstream out;
  out.precision(9);
  {
    std::lock_guard lock(mutex_);
    out << "# HELP milstol_http_requests_total HTTP requests by route, method and status.\n"
           "# TYPE milstol_http_requests_total counter\n";
    for (const auto& [key, by_status] : requests_) {
      const auto space = key.find(' ');
      for (const auto& [status, n] : by_status)
        out << "milstol_http_requests_total{method=\"" << key.substr(0, space) << "\",route=\""
            << key.substr(space + 1) << "\",status=\"" << status << "\"} " << n << "\n";
    }
    out << "# HELP milstol_http_request_duration_seconds Time from the request's arrival to its response.\n"
           "# TYPE milstol_http_request_duration_seconds histogram\n";
    for (const auto& [route, h] : latency_) {
      for (size_t i = 0; i < bucket_bounds_s.size(); ++i)
        out << "milstol_http_request_duration_seconds_bucket{route=\"" << route << "\",le=\"" << bucket_bounds_s[i]
            << "\"} " << h.buckets[i] << "\n";
      out << "milstol_http_request_duration_seconds_bucket{route=\"" << route << "\",le=\"+Inf\"} " << h.count
          << "\n";
      out << "milstol_http_request_duration_seconds_sum{route=\"" << route << "\"} " << h.sum_s << "\n";
      out << "milstol_http_request_duration_seconds_count{route=\"" << route << "\"} " << h.count << "\n";
    }
    out << "# HELP milstol_http_requests_shed_total Requests refused with 503 (connections, requests or body bytes "
           "over their limit).\n"
           "# TYPE milstol_http_requests_shed_total counter\nmilstol_http_requests_shed_total "
        << shed_ << "\n";
  }
  out << "# HELP milstol_http_requests_in_flight Requests being handled now.\n"
         "# TYPE milstol_http_requests_in_flight gauge\nmilstol_http_requests_in_flight "
      << in_flight << "\n"
      << "# HELP milstol_http_connections Client connections open now.\n"
         "# TYPE milstol_http_connections gauge\nmilstol_http_connections "
      << connections << "\n"
      << "# HELP milstol_http_body_bytes_in_flight Bytes of request bodies held now (read or being handled).\n"
         "# TYPE milstol_http_body_bytes_in_flight gauge\nmilstol_http_body_bytes_in_flight "
      << body_bytes_in_flight << "\n";
  auto cache = [&](const char* name, const auto& c) {
    out << "# HELP milstol_" << name << "_cache_hits_total Lookups that found their entry.\n"
        << "# TYPE milstol_" << name << "_cache_hits_total counter\n"
        << "milstol_" << name << "_cache_hits_total " << c.hits << "\n"
        << "# HELP milstol_" << name << "_cache_misses_total Lookups that did not.\n"
        << "# TYPE milstol_" << name << "_cache_misses_total counter\n"
        << "milstol_" << name << "_cache_misses_total " << c.misses << "\n"
        << "# HELP milstol_" << name << "_cache_evictions_total Entries evicted to stay within the byte limit.\n"
        << "# TYPE milstol_" << name << "_cache_evictions_total counter\n"
        << "milstol_" << name << "_cache_evictions_total " << c.evictions << "\n"
        << "# HELP milstol_" << name << "_cache_entries Entries held.\n"
        << "# TYPE milstol_" << name << "_cache_entries gauge\n"
        << "milstol_" << name << "_cache_entries " << c.entries << "\n"
        << "# HELP milstol_" << name << "_cache_bytes Bytes held, as the entries declare them.\n"
        << "# TYPE milstol_" << name << "_cache_bytes gauge\n"
        << "milstol_" << name << "_cache_bytes " << c.bytes << "\n"
        << "# HELP milstol_" << name << "_cache_capacity_bytes The byte limit.\n"
        << "# TYPE milstol_" << name << "_cache_capacity_bytes gauge\n"
        << "milstol_" << name << "_cache_capacity_bytes " << c.capacity_bytes << "\n";
  };
  cache("aircraft", s.aircraft_cache);
  cache("result", s.result_cache);
  cache("compression", compression);
  out << "# HELP milstol_solves_total Solver runs by phase (cache misses).\n"
         "# TYPE milstol_solves_total counter\n"
      << "milstol_solves_total{phase=\"takeoff\"} " << s.solves_takeoff << "\n"
      << "milstol_solves_total{phase=\"landing\"} " << s.solves_landing << "\n"
      << "# HELP milstol_solver_balance_iterations_total V1 balancing iterations over all takeoff solves.\n"
         "# TYPE milstol_solver_balance_iterations_total counter\n"
      << "milstol_solver_balance_iterations_total " << s.balance_iterations << "\n"
      << "# HELP milstol_solver_stall_iterations_total Stall-speed iterations over all solves.\n"
         "# TYPE milstol_solver_stall_iterations_total counter\n"
      << "milstol_solver_stall_iterations_total " << s.stall_iterations << "\n"
      << "# HELP milstol_solver_not_converged_total Solves that ended with a status other than balanced/ok.\n"
         "# TYPE milstol_solver_not_converged_total counter\n"
      << "milstol_solver_not_converged_total " << s.not_converged << "\n";
  return out.str();
}

}  // namespace milstol::server
