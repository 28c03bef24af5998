#include "http_server.hpp"

// httplib.h includes <resolv.h>, whose macro _res breaks Eigen: nothing here
// includes Eigen (the core keeps it private).
#include <httplib.h>
#include <spdlog/spdlog.h>

#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>

#include "buffered_stream.hpp"
#include "embedded_files.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/api/text.hpp"
#include "request_log.hpp"

namespace milstol::server {

// cpp-httplib's request parsing, routing and response writing, on a stream
// of our own: process_request is protected in httplib::Server.
class Router : public httplib::Server {
 public:
  bool process(httplib::Stream& stream, bool last, bool& closed) {
    return process_request(stream, last, closed, nullptr);
  }
  int listening_socket() const { return svr_sock_; }
};

namespace {

using Clock = std::chrono::steady_clock;

// What the logger and the metrics need to know about the request a thread
// is handling (cpp-httplib runs a request, its hooks and its logger on one
// thread).
struct RequestContext {
  Clock::time_point start;
  std::string route = "unmatched";
  bool counted = false;
  bool response_closes = false;
  PathMatch match;  // what the pre-routing hook found for the path
  std::string request_id;  // the X-Request-Id answered
  ContentCoding coding = ContentCoding::identity;  // what the client accepts
};
thread_local RequestContext current;

// Sent with every response, the page's and the API's alike.
const std::pair<const char*, const char*> security_headers[] = {
    {"X-Content-Type-Options", "nosniff"},
    {"X-Frame-Options", "DENY"},
    {"Content-Security-Policy",
     "default-src 'self'; img-src 'self' data:; object-src 'none'; base-uri 'none'; form-action 'self'; "
     "frame-ancestors 'none'"},
    {"Referrer-Policy", "no-referrer"},
};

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
// x-www-form-urlencoded, which is accepted when the body parses as JSON;
// no Content-Type at all is taken as JSON.
void require_media_type(const httplib::Request& req, BodyKind kind) {
  const std::string type = media_type(req);
  if (kind == BodyKind::json &&
      (type.empty() || type == "application/json" || type == "application/x-www-form-urlencoded" ||
       (type.size() > 5 && type.compare(type.size() - 5, 5, "+json") == 0)))
    return;
  if (kind == BodyKind::deck && (type.empty() || type == "text/plain" || type == "application/x-www-form-urlencoded" ||
                                 type == "application/octet-stream"))
    return;
  throw api::Problem(415, "unsupported-media-type",
                     kind == BodyKind::json ? "This route takes JSON" : "This route takes a MILSTOL input deck as text",
                     "Content-Type " + api::quoted_for_message(type) + " is not accepted here: send " +
                         (kind == BodyKind::json ? "application/json" : "the deck as text/plain"));
}

// Where the client's text is not UTF-8: the decoded path, a query parameter,
// a header value. Empty when all of it is.
std::string invalid_text(const httplib::Request& req) {
  if (api::first_invalid_utf8(req.path)) return "the path (after percent-decoding)";
  for (const auto& [name, value] : req.params) {
    if (api::first_invalid_utf8(name)) return "a query parameter's name";
    if (api::first_invalid_utf8(value)) return "query parameter " + name;
  }
  for (const auto& [name, value] : req.headers)
    if (api::first_invalid_utf8(value)) return "header " + name;
  return {};
}

const char* reason_phrase(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 413: return "Payload Too Large";
    case 414: return "URI Too Long";
    case 417: return "Expectation Failed";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 501: return "Not Implemented";
    case 503: return "Service Unavailable";
    case 505: return "HTTP Version Not Supported";
    default: return "Error";
  }
}

void set_problem(httplib::Response& res, const api::Problem& p) {
  const api::Response r = api::problem_response(p);
  res.status = r.status;
  res.set_content(r.body, r.content_type.c_str());
}

// A request nothing is routed to. One segment after /v1/aircraft/ as sent
// (before percent-decoding, so "..%2F" is one) names an aircraft this server
// does not have.
api::Problem no_route(const httplib::Request& req) {
  const std::string path = api::quoted_for_message(req.path);
  const std::string aircraft = "/v1/aircraft/";
  const std::string raw = req.target.substr(0, req.target.find('?'));
  if (raw.rfind(aircraft, 0) == 0 && raw.size() > aircraft.size() &&
      raw.find('/', aircraft.size()) == std::string::npos)
    return api::Problem(404, "unknown-aircraft", "Unknown aircraft id",
                        "no aircraft is stored under " + path + " (an aircraft id is one path segment)");
  return api::Problem(404, "not-found", "No such route",
                      "nothing is served at " + path + " (the API is under /v1; see /openapi.yaml)");
}

}  // namespace

HttpServer::HttpServer(const ServerConfig& config, api::Service& service, std::shared_ptr<spdlog::logger> log)
    : config_(config),
      service_(service),
      log_(std::move(log)),
      router_(std::make_unique<Router>()),
      compression_(config.compression_cache_bytes) {
  // cpp-httplib's default also sets SO_REUSEPORT, which lets a second server
  // bind the same port and silently take half its connections.
  router_->set_socket_options([](int sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  router_->set_keep_alive_timeout(std::chrono::duration_cast<std::chrono::seconds>(config.keep_alive_timeout).count());
  router_->set_keep_alive_max_count(static_cast<size_t>(config.keep_alive_max_requests));
  install_hooks();
  install_routes();
  FrontConfig front;
  front.framing.max_body_bytes = config.max_body_bytes;
  front.workers = static_cast<unsigned>(config.threads);
  front.max_connections = config.max_connections;
  front.max_in_flight = config.max_in_flight;
  front.max_body_bytes_in_flight = std::max(config.max_body_bytes_in_flight, config.max_body_bytes);
  front.keep_alive_max_requests = static_cast<size_t>(config.keep_alive_max_requests);
  front.keep_alive_timeout = config.keep_alive_timeout;
  front.header_timeout = config.header_timeout;
  front.body_grace = config.body_grace;
  front.min_body_bytes_per_s = config.min_body_bytes_per_s;
  front.write_timeout = config.write_timeout;
  front_ = std::make_unique<ConnectionFront>(front, static_cast<RequestHandler&>(*this));
}

HttpServer::~HttpServer() {
  front_.reset();  // joins the workers before the router goes
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

bool HttpServer::handle(const FramedRequest& request, std::string& out) {
  BufferedStream stream(request.text, out, request.remote_ip, request.remote_port);
  bool closed = false;
  current.response_closes = false;
  current.coding = accepted_coding(request.head.accept_encoding);
  bool ok = false;
  try {
    ok = router_->process(stream, request.last, closed);
  } catch (...) {
    ok = false;  // process_request guards the handlers; this guards the rest
  }
  return ok && !closed && !current.response_closes && !request.last;
}

std::string HttpServer::refusal(const Refusal& r) {
  const std::string id = new_request_id();
  const std::string body =
      api::problem_response(api::Problem(r.error.status, r.error.type, r.error.title, r.error.detail)).body;
  std::string out = "HTTP/1.1 " + std::to_string(r.error.status) + " " + reason_phrase(r.error.status) + "\r\n";
  out += "Content-Type: application/problem+json\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\nConnection: close\r\nX-Request-Id: " + id + "\r\n";
  if (r.retry_after_s > 0) out += "Retry-After: " + std::to_string(r.retry_after_s) + "\r\n";
  for (const auto& [name, value] : security_headers) out += std::string(name) + ": " + value + "\r\n";
  out += "\r\n" + body;
  const std::string method = r.head ? r.head->method : "-";
  try {
    metrics_.record("front", method, r.error.status, 0.0);
    if (r.error.status == 503) metrics_.record_shed();
    log_request(*log_, method, r.head ? api::quoted_for_message(r.head->target, 512) : "", r.error.status, 0.0, id,
                "front");
  } catch (...) {
  }
  return out;
}

bool HttpServer::answer_inline(const RequestHead& head) const {
  if (head.method != "GET" && head.method != "HEAD") return false;
  const std::string_view path = head.path();
  return path == "/healthz" || path == "/readyz" || path == "/metrics";
}

std::string HttpServer::metrics_text() const {
  const FrontStats front = front_->stats();
  return metrics_.render(service_.stats(), compression_.stats(), in_flight_.load(), front.connections,
                         front.body_bytes_in_flight);
}

api::Response HttpServer::asset(const std::string& path) const {
  for (const EmbeddedFile& f : embedded_files()) {
    if (path != f.path) continue;
    api::Response r{200, f.content_type, std::string(f.data, f.size), {}};
    if (!config_.static_dir.empty() && path != "/openapi.yaml") {
      std::ifstream in(config_.static_dir + f.path, std::ios::binary);  // a development copy, if present
      if (in) r.body.assign(std::istreambuf_iterator<char>(in), {});
    }
    r.headers.emplace_back("Cache-Control", "no-cache");
    return r;
  }
  throw api::Problem(404, "not-found", "No such route",
                     "nothing is served at " + api::quoted_for_message(path) + " (the API is under /v1; see /openapi.yaml)");
}

void HttpServer::install_hooks() {
  router_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    current.start = Clock::now();
    current.route = "unmatched";
    current.counted = true;
    current.response_closes = false;
    current.match = {};
    ++in_flight_;
    try {
      const std::string given = req.get_header_value("X-Request-Id");
      current.request_id = valid_request_id(given) ? given : new_request_id();
      res.set_header("X-Request-Id", current.request_id);
      if (const std::string where = invalid_text(req); !where.empty()) {
        set_problem(res, api::Problem(400, "invalid-utf8", "The request holds text that is not UTF-8",
                                      where + " is not valid UTF-8"));
        return httplib::Server::HandlerResponse::Handled;
      }
      current.match = match_path(req.path);
      const PathMatch& match = current.match;
      if (match.path_template.empty()) {
        set_problem(res, no_route(req));
        return httplib::Server::HandlerResponse::Handled;
      }
      current.route = match.path_template;
      const std::string listed = ", " + match.allow + ",";
      if (listed.find(", " + req.method + ",") == std::string::npos) {
        res.set_header("Allow", match.allow);
        if (req.method == "OPTIONS") {
          res.status = 204;
        } else {
          set_problem(res, api::Problem(405, "method-not-allowed", "Method not allowed",
                                        req.method + " is not allowed on " + api::quoted_for_message(req.path) +
                                            "; allowed: " + match.allow));
        }
        return httplib::Server::HandlerResponse::Handled;
      }
    } catch (...) {
      set_problem(res, api::Problem(500, "internal", "Internal error", "the server failed on this request"));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  router_->set_exception_handler([this](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    // Runs inside a catch block on a worker thread: it must not throw.
    try {
      std::string what = "unknown exception";
      try {
        if (ep) std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      log_->error("unhandled exception: {}", api::quoted_for_message(what, 2000));
      set_problem(res, api::Problem(500, "internal", "Internal error",
                                    "the server failed on this request; it has been logged"));
    } catch (...) {
      res.status = 500;
    }
  });

  // For the statuses cpp-httplib sets itself (a request line it cannot parse,
  // a bad Range): a problem body where there is none.
  router_->set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    try {
      const std::string where = req.method.empty() ? " (the request line or headers were refused)"
                                                   : " on " + req.method + " " + api::quoted_for_message(req.path);
      set_problem(res, api::Problem(res.status, "http-" + std::to_string(res.status), "The request could not be handled",
                                    "HTTP status " + std::to_string(res.status) + where));
    } catch (...) {
    }
  });

  router_->set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
    for (const auto& [name, value] : security_headers) res.set_header(name, value);
  });

  router_->set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    try {
      const double seconds = std::chrono::duration<double>(Clock::now() - current.start).count();
      current.response_closes = res.get_header_value("Connection") == "close";
      if (current.counted) {
        --in_flight_;
        current.counted = false;
      }
      metrics_.record(current.route, req.method, res.status, seconds);
      log_request(*log_, req.method, req.path, res.status, seconds, current.request_id, current.route);
      current.request_id.clear();  // a request refused before routing has none
    } catch (...) {
    }
  });
}

// One handler per method: the pre-routing hook has matched the path against
// the route table and refused what it does not route, so the handler only
// runs the route it found.
// Text answers go compressed in the coding the client accepts, at the level
// their size calls for (response_encoding.hpp), from the compression cache
// when the same answer went before; each says it varies with Accept-Encoding.
void HttpServer::set_body(httplib::Response& res, const api::Response& r) {
  const std::string_view type(r.content_type);
  const bool text = type.rfind("text/", 0) == 0 || type.rfind("application/json", 0) == 0 ||
                    type.rfind("application/yaml", 0) == 0 || type.find("javascript") != std::string_view::npos ||
                    type.find("+json") != std::string_view::npos || type.find("svg") != std::string_view::npos;
  if (text) res.set_header("Vary", "Accept-Encoding");
  if (text && current.coding != ContentCoding::identity && r.body.size() >= min_compressed_bytes) {
    const auto compressed = compression_.compressed(r.body, current.coding);
    if (!compressed->empty() && compressed->size() < r.body.size()) {
      res.set_header("Content-Encoding", coding_name(current.coding));
      res.set_content(*compressed, r.content_type.c_str());
      return;
    }
  }
  res.set_content(r.body, r.content_type.c_str());
}

void HttpServer::install_routes() {
  const auto answer = [this](const RouteEntry& entry, const httplib::Request& req, httplib::Response& res,
                             std::string_view content) {
    RouteContext context{service_, *this};
    try {
      const api::Response r = entry.handler(context, Call{req, content, entry.by_id ? current.match.id : ""});
      res.status = r.status;
      for (const auto& [name, value] : r.headers) res.set_header(name, value);
      if (!r.content_type.empty()) set_body(res, r);
    } catch (const api::Problem& p) {
      set_problem(res, p);
    }
  };
  router_->Get(".*", [answer](const httplib::Request& req, httplib::Response& res) {
    answer(*current.match.get, req, res, {});
  });
  // The front has read the whole body and framed it with one Content-Length
  // within the limit: reading it here cannot block or overrun.
  router_->Post(".*", [answer](const httplib::Request& req, httplib::Response& res,
                               const httplib::ContentReader& reader) {
    const RouteEntry& entry = *current.match.post;
    try {
      require_media_type(req, entry.body);
    } catch (const api::Problem& p) {
      set_problem(res, p);
      return;
    }
    std::string content;
    if (req.has_header("Content-Length"))
      reader([&](const char* data, size_t length) {
        content.append(data, length);
        return true;
      });
    answer(entry, req, res, content);
  });
}

int HttpServer::bind() {
  const int port = config_.port == 0 ? router_->bind_to_any_port(config_.host)
                                     : (router_->bind_to_port(config_.host, config_.port) ? config_.port : -1);
  if (port <= 0) return -1;
  listen_fd_ = router_->listening_socket();
  // cpp-httplib listens with a backlog of 5: a burst of new connections
  // overflows it. Listening again on the bound socket raises it.
  ::listen(listen_fd_, 1024);
  return port;
}

bool HttpServer::run() {
  if (listen_fd_ < 0) return false;
  front_->run(listen_fd_);
  return true;
}

void HttpServer::stop() {
  draining_ = true;
  front_->stop();
}

std::string HttpServer::serve_bytes(std::string_view input) {
  FramingLimits limits;
  limits.max_body_bytes = config_.max_body_bytes;
  RequestAssembler assembler(limits);
  std::string in(input), out;
  for (;;) {
    FramingError error;
    const RequestAssembler::Step step = assembler.step(in, error);
    if (step == RequestAssembler::Step::need_more) break;  // the client stopped sending
    if (step == RequestAssembler::Step::head_ready) continue;
    if (step == RequestAssembler::Step::refused) {
      out += refusal({error, 0, assembler.reading_body() ? &assembler.head() : nullptr});
      break;
    }
    FramedRequest request = assembler.take();
    request.remote_ip = "127.0.0.1";
    if (!handle(request, out)) break;
  }
  return out;
}

}  // namespace milstol::server
