// Fuzzes the HTTP layer itself: the bytes a client sends on one connection
// go through the server's framing, routing, handlers, error paths and
// request log (HttpServer::serve_bytes), as a socket's bytes would. Any
// crash, leak or exception that escapes is a bug; every answer must be HTTP.
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "http_server.hpp"

namespace {

milstol::server::ServerConfig fuzz_config() {
  milstol::server::ServerConfig c;
  c.threads = 1;
  c.max_body_bytes = 1 << 16;
  c.service.max_grid_cases = 70;
  c.service.compute_deadline = std::chrono::milliseconds(500);
  c.service.result_cache_bytes = 1 << 20;
  c.service.aircraft_cache_bytes = 1 << 20;
  c.service.matrix_threads = 1;
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const milstol::server::ServerConfig config = fuzz_config();
  static milstol::api::Service service(config.service);
  static milstol::server::HttpServer server(config, service, [] {
    auto log = std::make_shared<spdlog::logger>("fuzz", std::make_shared<spdlog::sinks::null_sink_mt>());
    log->set_level(spdlog::level::info);  // the request log line is built for every request
    return log;
  }());
  const std::string out = server.serve_bytes(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!out.empty() && out.rfind("HTTP/1.1 ", 0) != 0) std::abort();  // an answer that is not HTTP
  return 0;
}
