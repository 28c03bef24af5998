#pragma once
// The server's settings: defaults that run with no configuration, then
// MILSTOL_* environment variables, then command-line flags.
#include <chrono>
#include <cstddef>
#include <string>

#include "milstol/api/service.hpp"

namespace milstol::server {

struct ServerConfig {
  std::string host = "0.0.0.0";
  int port = 8080;
  // Workers, each handling one whole request at a time: for quick requests
  // (one run each) and for grids (route_table.hpp, Lane). 0: two per core,
  // and one per core. docs/performance.md ("Threads") has why so few.
  int threads = 0;
  int grid_threads = 0;
  size_t max_body_bytes = 4u << 20;  // request body limit, chunked or not (docs/api.md, "Limits")
  size_t max_body_bytes_in_flight = 16u << 20;  // bodies held at once; beyond it: 503
  size_t max_in_flight = 512;        // requests queued or being handled; beyond it: 503 with Retry-After
  size_t max_connections = 4096;     // beyond it a new connection gets 503
  std::chrono::milliseconds header_timeout{10000};  // a request's line and headers, from its first byte
  std::chrono::milliseconds body_grace{5000};       // then the body must average min_body_bytes_per_s
  size_t min_body_bytes_per_s = 16384;
  std::chrono::milliseconds write_timeout{10000};   // plus the answer's size at min_body_bytes_per_s
  std::chrono::milliseconds keep_alive_timeout{5000};
  int keep_alive_max_requests = 10000;
  size_t compression_cache_bytes = 32u << 20;  // answers kept compressed
  std::string log_level = "info";
  std::string static_dir;  // serve the web page from here instead of the embedded copy
  api::ServiceConfig service;
};

// Throws std::invalid_argument with a message naming the flag or variable.
// The thread counts come back resolved (never 0).
ServerConfig load_config(int argc, char** argv);
// A thread count as configured, or `per_core` per core when it is 0.
int threads_or_per_core(int configured, int per_core);
std::string usage();

}  // namespace milstol::server
