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
  int threads = 64;                  // connection workers (one per keep-alive connection)
  size_t max_body_bytes = 8u << 20;  // request body limit, chunked or not
  size_t max_in_flight = 512;        // beyond it: 503 with Retry-After
  std::chrono::seconds read_timeout{10};
  std::chrono::seconds write_timeout{10};
  std::chrono::seconds keep_alive_timeout{5};
  int keep_alive_max_requests = 10000;
  std::string log_level = "info";
  std::string static_dir;  // serve the web page from here instead of the embedded copy
  api::ServiceConfig service;
};

// Throws std::invalid_argument with a message naming the flag or variable.
ServerConfig load_config(int argc, char** argv);
std::string usage();

}  // namespace milstol::server
