#pragma once
// The HTTP process around the service: routes, body and connection limits,
// load shedding, request ids, one log line per request, metrics, and a
// graceful stop that lets requests in flight finish.
#include <atomic>
#include <memory>
#include <string>

#include "config.hpp"
#include "metrics.hpp"
#include "milstol/api/service.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace spdlog {
class logger;
}

namespace milstol::server {

class HttpServer {
 public:
  HttpServer(const ServerConfig& config, api::Service& service, std::shared_ptr<spdlog::logger> log);
  ~HttpServer();

  // Binds the listening socket; returns the port (the chosen one for port 0),
  // or -1 when the address cannot be bound.
  int bind();
  // Serves until stop(); returns false if the server could not run.
  bool run();
  // Stops accepting, lets requests in flight finish, then run() returns.
  void stop();

 private:
  void install_routes();
  void install_hooks();
  void respond(httplib::Response& res, const api::Response& r) const;
  std::string read_body(const httplib::Request& req, const void* content_reader) const;

  const ServerConfig& config_;
  api::Service& service_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<httplib::Server> http_;
  Metrics metrics_;
  std::atomic<size_t> in_flight_{0};
  std::atomic<bool> draining_{false};
};

}  // namespace milstol::server
