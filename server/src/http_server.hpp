#pragma once
// The HTTP process around the service: the connection front (every request
// read whole, with deadlines and admission limits, before a worker sees it),
// the routes of the route table, request ids, one log line per request,
// metrics, security headers, and a graceful stop that lets requests in
// flight finish.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "config.hpp"
#include "connection_front.hpp"
#include "metrics.hpp"
#include "response_encoding.hpp"
#include "milstol/api/service.hpp"
#include "route_table.hpp"

namespace spdlog {
class logger;
}

namespace milstol::server {

class HttpRequest;
struct HttpResponse;

class HttpServer final : private RequestHandler, private ServerState {
 public:
  HttpServer(const ServerConfig& config, api::Service& service, std::shared_ptr<spdlog::logger> log);
  ~HttpServer() override;

  // Binds the listening socket; returns the port (the chosen one for port 0),
  // or -1 when the address cannot be bound.
  int bind();
  // Serves until stop(); returns false if the server could not run.
  bool run();
  // Stops accepting, lets requests in flight finish, then run() returns.
  void stop();

  // The whole server on raw bytes, without a socket: the bytes one client
  // sends on one connection in, every byte the server answers out, through
  // the same framing, routing, handlers, error paths and logger as a real
  // connection (the HTTP fuzz target drives it).
  std::string serve_bytes(std::string_view input);

 private:
  // RequestHandler: what the front calls.
  bool handle(const FramedRequest& request, std::string& out) override;
  std::string refusal(const Refusal& refusal) override;
  bool answer_inline(const RequestHead& head) const override;
  bool grid(const RequestHead& head) const override;
  void tick() override;  // the request log's buffer goes out
  // ServerState: what the routes read.
  bool draining() const override { return draining_; }
  std::string metrics_text() const override;
  api::Response asset(const std::string& path) const override;

  void respond(const HttpRequest& req, std::string_view accept_encoding, HttpResponse& res, std::string& route);
  void set_body(HttpResponse& res, const api::Response& r, ContentCoding coding);

  const ServerConfig& config_;
  api::Service& service_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<ConnectionFront> front_;
  Metrics metrics_;
  CompressionCache compression_;
  const std::string keep_alive_headers_;  // on an answer after which the connection stays open
  const uint64_t request_id_seed_;
  std::atomic<uint64_t> requests_numbered_{0};  // the ids this server has made
  std::atomic<size_t> in_flight_{0};
  std::atomic<bool> draining_{false};
  int listen_fd_ = -1;
};

}  // namespace milstol::server
