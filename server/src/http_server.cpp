#include "http_server.hpp"

// httplib.h includes <resolv.h>, whose macro _res breaks Eigen: nothing here
// includes Eigen (the core keeps it private).
#include <httplib.h>
#include <spdlog/spdlog.h>

#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>
#include <regex>
#include <thread>

#include "embedded_files.hpp"
#include "milstol/api/problem.hpp"
#include "request_log.hpp"

namespace milstol::server {
namespace {

using Clock = std::chrono::steady_clock;

// cpp-httplib 0.11 listens with a backlog of 5: a burst of new connections
// overflows it and the clients' SYNs are retried a second later. Listening
// again on the bound socket raises the backlog (Linux keeps the socket).
class BackloggedServer : public httplib::Server {
 public:
  bool raise_backlog(int backlog) { return ::listen(svr_sock_, backlog) == 0; }
};

// What the logger and the metrics need to know about the request a worker
// thread is handling (httplib runs a request and its logger on one thread).
struct RequestContext {
  Clock::time_point start;
  std::string route = "unmatched";
  bool counted = false;
};
thread_local RequestContext current;

struct RouteInfo {
  std::regex pattern;
  std::string allow;
};

const std::vector<RouteInfo>& known_routes() {
  static const std::vector<RouteInfo> routes = {
      {std::regex("/"), "GET, HEAD"},
      {std::regex("/healthz"), "GET, HEAD"},
      {std::regex("/readyz"), "GET, HEAD"},
      {std::regex("/metrics"), "GET, HEAD"},
      {std::regex("/[A-Za-z0-9_.-]+\\.(yaml|html|js|css|svg|png)"), "GET, HEAD"},
      {std::regex("/v1/aircraft"), "GET, HEAD, POST"},
      {std::regex("/v1/aircraft/[^/]+"), "GET, HEAD"},
      {std::regex("/v1/aircraft/[^/]+/(takeoff|landing|matrix|charts|(takeoff|landing)/(weight-limit|sensitivities))"),
       "POST"},
      {std::regex("/v1/(takeoff|landing|performance/matrix|decks|charts|(takeoff|landing)/(weight-limit|sensitivities))"),
       "POST"},
  };
  return routes;
}

bool valid_request_id(const std::string& id) {
  if (id.empty() || id.size() > 128) return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

std::string new_request_id() {
  thread_local std::mt19937_64 random(std::random_device{}() ^
                                      static_cast<uint64_t>(Clock::now().time_since_epoch().count()));
  static const char* hex = "0123456789abcdef";
  std::string id(16, '0');
  uint64_t v = random();
  for (char& c : id) {
    c = hex[v & 15];
    v >>= 4;
  }
  return id;
}

std::string media_type(const httplib::Request& req) {
  std::string type = req.get_header_value("Content-Type");
  type = type.substr(0, type.find(';'));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return type;
}

// JSON routes take application/json or any +json type; curl -d sends
// x-www-form-urlencoded, which is accepted when the body parses as JSON.
void require_json(const httplib::Request& req) {
  const std::string type = media_type(req);
  if (type.empty() || type == "application/json" || type == "application/x-www-form-urlencoded" ||
      (type.size() > 5 && type.compare(type.size() - 5, 5, "+json") == 0))
    return;
  throw api::Problem(415, "unsupported-media-type", "This route takes JSON",
                     "Content-Type " + type + " is not accepted here: send application/json");
}

void require_deck(const httplib::Request& req) {
  const std::string type = media_type(req);
  if (type.empty() || type == "text/plain" || type == "application/x-www-form-urlencoded" ||
      type == "application/octet-stream")
    return;
  throw api::Problem(415, "unsupported-media-type", "This route takes a MILSTOL input deck as text",
                     "Content-Type " + type + " is not accepted here: send the deck as text/plain");
}

// The lowercased media ranges of an Accept header with their q values.
std::vector<std::pair<std::string, double>> accepted(const std::string& header) {
  std::vector<std::pair<std::string, double>> out;
  size_t start = 0;
  while (start < header.size()) {
    size_t end = header.find(',', start);
    if (end == std::string::npos) end = header.size();
    const std::string item = header.substr(start, end - start);
    start = end + 1;
    const size_t semicolon = item.find(';');
    std::string type = item.substr(0, semicolon);
    type.erase(0, type.find_first_not_of(' '));
    type.erase(type.find_last_not_of(' ') + 1);
    for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    double q = 1.0;
    const size_t q_at = semicolon == std::string::npos ? std::string::npos : item.find("q=", semicolon);
    if (q_at != std::string::npos) {
      try {
        q = std::stod(item.substr(q_at + 2));
      } catch (const std::exception&) {
        q = 0.0;  // an unreadable weight: not acceptable
      }
    }
    if (!type.empty()) out.emplace_back(type, q);
  }
  return out;
}

api::Problem invalid_query(const std::string& detail) {
  return api::Problem(400, "invalid-query", "A query parameter has a value this route does not take", detail);
}

// What a chart request asks for: ?format=json|csv, else the Accept header
// (CSV when it names text/csv and does not prefer JSON; never a 406), and
// ?table=points|weight-limits for the CSV.
api::ChartFormat chart_format(const httplib::Request& req) {
  bool csv = false;
  if (req.has_param("format")) {
    const std::string format = req.get_param_value("format");
    if (format != "json" && format != "csv") throw invalid_query("?format=" + format + ": must be json or csv");
    csv = format == "csv";
  } else {
    double csv_q = 0.0, json_q = -1.0;
    for (const auto& [type, q] : accepted(req.get_header_value("Accept"))) {
      if (type == "text/csv") csv_q = std::max(csv_q, q);
      if (type == "application/json") json_q = std::max(json_q, q);
    }
    csv = csv_q > 0.0 && csv_q >= json_q;
  }
  const std::string table = req.has_param("table") ? req.get_param_value("table") : "points";
  if (table != "points" && table != "weight-limits")
    throw invalid_query("?table=" + table + ": must be points or weight-limits");
  if (!csv && table != "points")
    throw invalid_query("?table=" + table + " is a CSV table: add format=csv (or send Accept: text/csv)");
  if (!csv) return api::ChartFormat::json;
  return table == "points" ? api::ChartFormat::csv_points : api::ChartFormat::csv_weight_limits;
}

}  // namespace

HttpServer::HttpServer(const ServerConfig& config, api::Service& service, std::shared_ptr<spdlog::logger> log)
    : config_(config), service_(service), log_(std::move(log)), http_(std::make_unique<BackloggedServer>()) {
  const size_t threads = static_cast<size_t>(config.threads);
  http_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  http_->set_tcp_nodelay(true);
  // cpp-httplib's default also sets SO_REUSEPORT, which lets a second server
  // bind the same port and silently take half its connections.
  http_->set_socket_options([](int sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  http_->set_payload_max_length(config.max_body_bytes);
  http_->set_read_timeout(config.read_timeout);
  http_->set_write_timeout(config.write_timeout);
  http_->set_keep_alive_timeout(config.keep_alive_timeout.count());
  http_->set_keep_alive_max_count(static_cast<size_t>(config.keep_alive_max_requests));
  install_hooks();
  install_routes();
}

HttpServer::~HttpServer() = default;

void HttpServer::respond(httplib::Response& res, const api::Response& r) const {
  res.status = r.status;
  // The rest of a refused body was never read: the connection cannot carry
  // another request.
  if (r.status == 413) res.set_header("Connection", "close");
  for (const auto& [name, value] : r.headers) res.set_header(name, value);
  if (!r.content_type.empty()) res.set_content(r.body, r.content_type.c_str());
}

std::string HttpServer::read_body(const httplib::Request& req, const void* reader) const {
  const auto& content_reader = *static_cast<const httplib::ContentReader*>(reader);
  std::string body;
  bool too_large = false;
  const size_t limit = config_.max_body_bytes;
  const auto too_large_problem = [&] {
    return api::Problem(413, "body-too-large", "The request body is larger than this service accepts",
                        "the body exceeds " + std::to_string(limit) + " bytes");
  };
  const bool chunked = req.get_header_value("Transfer-Encoding").find("chunked") != std::string::npos;
  if (!chunked && !req.has_header("Content-Length")) return {};  // no body at all
  size_t declared = 0;
  if (req.has_header("Content-Length")) {
    const std::string text = req.get_header_value("Content-Length");
    const bool digits = !text.empty() && text.size() <= 18 && text.find_first_not_of("0123456789") == std::string::npos;
    declared = digits ? std::stoull(text) : limit + 1;
  }
  // A refused chunked body is still read and discarded, up to a bound, before
  // the 413 goes out: closing with unread data makes the kernel send a reset,
  // and a client still writing would lose the answer (a lingering close, as
  // nginx does). Beyond the bound the connection is simply cut.
  const size_t drain_limit = std::max<size_t>(limit, size_t{1} << 20);
  size_t drained = 0;
  const bool complete = content_reader([&](const char* data, size_t length) {
    if (too_large || body.size() + length > limit) {
      too_large = true;
      drained += length;
      return drained <= drain_limit;
    }
    body.append(data, length);
    return true;
  });
  // Past the limit httplib skips a declared body itself, so the connection
  // stays usable.
  if (too_large || declared > limit) throw too_large_problem();
  if (!complete)
    throw api::Problem(400, "incomplete-body", "The request body could not be read",
                       "the connection ended before the body was complete (" + req.method + " " + req.path + ")");
  return body;
}

void HttpServer::install_hooks() {
  http_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    current = RequestContext{Clock::now(), "unmatched", true};
    const std::string given = req.get_header_value("X-Request-Id");
    res.set_header("X-Request-Id", valid_request_id(given) ? given : new_request_id());
    if (++in_flight_ > config_.max_in_flight && req.path != "/healthz" && req.path != "/readyz") {
      metrics_.record_shed();
      current.route = "shed";
      res.set_header("Retry-After", "1");
      respond(res, api::problem_response(api::Problem(503, "overloaded", "Too many requests in flight",
                                                      "the server is at its limit of " +
                                                          std::to_string(config_.max_in_flight) +
                                                          " requests in flight; retry shortly")));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  http_->set_exception_handler([this](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    // Runs inside a catch block on a worker thread: it must not throw.
    std::string what = "unknown exception";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    try {
      log_->error("unhandled exception: {}", what);
      respond(res, api::problem_response(api::Problem(500, "internal", "Internal error",
                                                      "the server failed on this request; it has been logged")));
    } catch (...) {
      res.status = 500;
    }
  });

  http_->set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 404) {
      for (const RouteInfo& r : known_routes()) {
        if (std::regex_match(req.path, r.pattern) && r.allow.find(req.method) == std::string::npos) {
          res.status = 405;
          res.set_header("Allow", r.allow);
          res.set_content(api::problem_response(api::Problem(405, "method-not-allowed", "Method not allowed",
                                                             req.method + " is not allowed on " + req.path +
                                                                 "; allowed: " + r.allow))
                              .body,
                          "application/problem+json");
          return;
        }
      }
      res.set_content(api::problem_response(api::Problem(404, "not-found", "No such route",
                                                         "nothing is served at " + req.path +
                                                             " (the API is under /v1; see /openapi.yaml)"))
                          .body,
                      "application/problem+json");
      return;
    }
    if (res.status == 413) {
      res.set_content(api::problem_response(api::Problem(413, "body-too-large",
                                                         "The request body is larger than this service accepts",
                                                         "the body exceeds the limit of " +
                                                             std::to_string(config_.max_body_bytes) + " bytes"))
                          .body,
                      "application/problem+json");
      return;
    }
    res.set_content(api::problem_response(api::Problem(res.status, "http-" + std::to_string(res.status),
                                                       "The request could not be handled",
                                                       req.method.empty()
                                                           ? "HTTP status " + std::to_string(res.status) +
                                                                 " (the request line or headers were refused)"
                                                           : "HTTP status " + std::to_string(res.status) + " on " +
                                                                 req.method + " " + req.path))
                        .body,
                    "application/problem+json");
  });

  http_->set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    const double seconds = std::chrono::duration<double>(Clock::now() - current.start).count();
    if (current.counted) {
      --in_flight_;
      current.counted = false;
    }
    metrics_.record(current.route, req.method, res.status, seconds);
    log_request(*log_, req.method, req.path, res.status, seconds, res.get_header_value("X-Request-Id"),
                current.route);
  });
}

void HttpServer::install_routes() {
  using httplib::ContentReader;
  using httplib::Request;
  using httplib::Response;

  // A handler that maps Problems to problem+json and labels the route.
  auto guarded = [this](const char* route, auto&& body) {
    return [this, route, body](const Request& req, Response& res) {
      current.route = route;
      try {
        respond(res, body(req));
      } catch (const api::Problem& p) {
        respond(res, api::problem_response(p));
      }
    };
  };
  auto posted = [this](const char* route, bool deck, auto&& body) {
    return [this, route, deck, body](const Request& req, Response& res, const ContentReader& reader) {
      current.route = route;
      try {
        deck ? require_deck(req) : require_json(req);
        const std::string content = read_body(req, &reader);
        respond(res, body(req, content));
      } catch (const api::Problem& p) {
        respond(res, api::problem_response(p));
      }
    };
  };

  http_->Get("/healthz", guarded("/healthz", [](const Request&) {
               return api::Response{200, "application/json", R"({"status":"ok"})", {}};
             }));
  http_->Get("/readyz", guarded("/readyz", [this](const Request&) {
               if (draining_) return api::Response{503, "application/json", R"({"status":"draining"})", {}};
               return api::Response{200, "application/json", R"({"status":"ready"})", {}};
             }));
  http_->Get("/metrics", guarded("/metrics", [this](const Request&) {
               return api::Response{200, "text/plain; version=0.0.4",
                                    metrics_.render(service_.stats(), in_flight_.load()), {}};
             }));
  http_->Get("/v1/aircraft", guarded("/v1/aircraft", [this](const Request&) { return service_.list_aircraft(); }));
  http_->Get(R"(/v1/aircraft/([^/]+))", guarded("/v1/aircraft/{id}", [this](const Request& req) {
               return service_.get_aircraft(req.matches[1], req.get_header_value("If-None-Match"));
             }));
  http_->Post("/v1/aircraft", posted("/v1/aircraft", false, [this](const Request&, const std::string& b) {
                return service_.post_aircraft(b);
              }));
  http_->Post("/v1/takeoff", posted("/v1/takeoff", false, [this](const Request&, const std::string& b) {
                return service_.takeoff(b);
              }));
  http_->Post("/v1/landing", posted("/v1/landing", false, [this](const Request&, const std::string& b) {
                return service_.landing(b);
              }));
  http_->Post("/v1/performance/matrix",
              posted("/v1/performance/matrix", false,
                     [this](const Request&, const std::string& b) { return service_.matrix(b); }));
  http_->Post(R"(/v1/aircraft/([^/]+)/takeoff)",
              posted("/v1/aircraft/{id}/takeoff", false, [this](const Request& req, const std::string& b) {
                return service_.takeoff(b, req.matches[1]);
              }));
  http_->Post(R"(/v1/aircraft/([^/]+)/landing)",
              posted("/v1/aircraft/{id}/landing", false, [this](const Request& req, const std::string& b) {
                return service_.landing(b, req.matches[1]);
              }));
  http_->Post(R"(/v1/aircraft/([^/]+)/matrix)",
              posted("/v1/aircraft/{id}/matrix", false, [this](const Request& req, const std::string& b) {
                return service_.matrix(b, req.matches[1]);
              }));
  http_->Post("/v1/decks", posted("/v1/decks", true, [this](const Request&, const std::string& b) {
                return service_.deck(b);
              }));

  // The planner analyses, each also under /v1/aircraft/{id}/ (so that a load
  // balancer hashing on the path's id sends it where the aircraft is).
  struct AnalysisRoute {
    const char* route;
    const char* by_id_route;
    api::Response (api::Service::*serve)(std::string_view, const std::string&);
  };
  static constexpr AnalysisRoute analysis_routes[] = {
      {"/v1/takeoff/weight-limit", "/v1/aircraft/{id}/takeoff/weight-limit", &api::Service::takeoff_weight_limit},
      {"/v1/landing/weight-limit", "/v1/aircraft/{id}/landing/weight-limit", &api::Service::landing_weight_limit},
      {"/v1/takeoff/sensitivities", "/v1/aircraft/{id}/takeoff/sensitivities", &api::Service::takeoff_sensitivities},
      {"/v1/landing/sensitivities", "/v1/aircraft/{id}/landing/sensitivities", &api::Service::landing_sensitivities},
  };
  for (const AnalysisRoute& a : analysis_routes) {
    const auto serve = a.serve;
    http_->Post(a.route, posted(a.route, false, [this, serve](const Request&, const std::string& b) {
                  return (service_.*serve)(b, {});
                }));
    std::string by_id = a.by_id_route;
    by_id.replace(by_id.find("{id}"), 4, "([^/]+)");
    http_->Post(by_id, posted(a.by_id_route, false, [this, serve](const Request& req, const std::string& b) {
                  return (service_.*serve)(b, req.matches[1]);
                }));
  }
  http_->Post("/v1/charts", posted("/v1/charts", false, [this](const Request& req, const std::string& b) {
                return service_.charts(b, {}, chart_format(req));
              }));
  http_->Post(R"(/v1/aircraft/([^/]+)/charts)",
              posted("/v1/aircraft/{id}/charts", false, [this](const Request& req, const std::string& b) {
                return service_.charts(b, req.matches[1], chart_format(req));
              }));

  // Embedded files: the OpenAPI document and the web page.
  for (const EmbeddedFile& f : embedded_files()) {
    const std::string path = f.path;
    const std::string route = path == "/index.html" ? "/" : path;
    auto serve = guarded(route == "/" ? "/" : "/static", [this, f](const Request&) {
      api::Response r{200, f.content_type, std::string(f.data, f.size), {}};
      if (!config_.static_dir.empty() && std::string(f.path) != "/openapi.yaml") {
        std::ifstream in(config_.static_dir + f.path, std::ios::binary);  // a development copy, if present
        if (in) r.body.assign(std::istreambuf_iterator<char>(in), {});
      }
      r.headers.emplace_back("Cache-Control", "no-cache");
      return r;
    });
    http_->Get(route, serve);
  }
}

int HttpServer::bind() {
  const int port = config_.port == 0 ? http_->bind_to_any_port(config_.host)
                                     : (http_->bind_to_port(config_.host, config_.port) ? config_.port : -1);
  if (port > 0) static_cast<BackloggedServer&>(*http_).raise_backlog(1024);
  return port;
}

bool HttpServer::run() { return http_->listen_after_bind(); }

void HttpServer::stop() {
  draining_ = true;
  http_->stop();
}

}  // namespace milstol::server
