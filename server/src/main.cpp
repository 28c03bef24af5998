// milstol-server: the HTTP/JSON service. Starts with no configuration on port
// 8080 with the report's sample aircraft built in; SIGTERM or SIGINT stop it
// after the requests in flight finish.
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include "config.hpp"
#include "http_server.hpp"
#include "milstol/api/service.hpp"
#include "request_log.hpp"

namespace {

// Blocks SIGTERM and SIGINT in every thread; one thread waits for them.
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace milstol;
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << server::usage();
    return 0;
  }
  server::ServerConfig config;
  try {
    config = server::load_config(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "milstol-server: %s\n", e.what());
    return 2;
  }

  auto log = spdlog::stdout_logger_mt("milstol");
  log->set_pattern("%v");
  log->set_level(spdlog::level::from_str(config.log_level));
  // A request line goes out when the buffer fills or at the front's next
  // tick (HttpServer::tick, every 0.1 s), not with a write of its own: a
  // write per request, under the sink's lock, cost a cached takeoff some
  // 15 % of the server's CPU (57 us against 49 us a request). Warnings and
  // errors go out at once, and the lifecycle events flush themselves.
  log->flush_on(spdlog::level::warn);

  // A client that goes away mid-response must not kill the server.
  std::signal(SIGPIPE, SIG_IGN);
  const sigset_t signals = stop_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  api::Service service(config.service);
  server::HttpServer http(config, service, log);
  const int port = http.bind();
  if (port < 0) {
    std::fprintf(stderr, "milstol-server: cannot listen on %s:%d\n", config.host.c_str(), config.port);
    return 1;
  }

  std::thread waiter([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    server::log_event(*log, "stopping", "{\"signal\":" + std::to_string(signal) + "}");
    http.stop();
  });
  server::log_event(*log, "listening",
                    "{\"host\":\"" + config.host + "\",\"port\":" + std::to_string(port) +
                        ",\"threads\":" + std::to_string(config.threads) +
                        ",\"grid_threads\":" + std::to_string(config.grid_threads) + ",\"sample_aircraft\":\"" +
                        api::Service::sample_aircraft_id + "\"}");
  const bool ok = http.run();
  server::log_event(*log, "stopped", ok ? "{}" : "{\"error\":true}");
  // The waiter still waits when run() ended on its own: wake it.
  if (waiter.joinable()) {
    pthread_kill(waiter.native_handle(), SIGTERM);
    waiter.join();
  }
  return ok ? 0 : 1;
}
