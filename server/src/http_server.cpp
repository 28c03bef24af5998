#include "http_server.hpp"

#include <netdb.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <random>

#include "embedded_files.hpp"
#include "http_request.hpp"
#include "http_response.hpp"
#include "milstol/api/problem.hpp"
#include "milstol/api/text.hpp"
#include "request_log.hpp"
#include "text_lists.hpp"

namespace milstol::server {

namespace {

using Clock = std::chrono::steady_clock;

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

// Sixteen hex digits from the n-th request of a server started with `seed`:
// splitmix64's finalizer is a bijection, so no two requests of one process
// share an id. The ids are for finding a request in the logs, not secrets.
std::string request_id_of(uint64_t seed, uint64_t n) {
  uint64_t v = seed + n * 0x9E3779B97F4A7C15ull;
  v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
  v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
  v ^= v >> 31;
  static constexpr char hex[] = "0123456789abcdef";
  std::string id(16, '0');
  for (char& c : id) {
    c = hex[v & 15];
    v >>= 4;
  }
  return id;
}

uint64_t random_seed() {
  std::random_device device;
  return (static_cast<uint64_t>(device()) << 32 | device()) ^
         static_cast<uint64_t>(Clock::now().time_since_epoch().count());
}

std::string media_type(const HttpRequest& req) {
  const std::string type = req.header("Content-Type");
  return ascii_lower(trim_blanks(std::string_view(type).substr(0, type.find(';'))));
}

// JSON routes take application/json or any +json type; curl -d sends
// x-www-form-urlencoded, which is accepted when the body parses as JSON;
// no Content-Type at all is taken as JSON.
void require_media_type(const HttpRequest& req, BodyKind kind) {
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
std::string invalid_text(const HttpRequest& req) {
  if (api::first_invalid_utf8(req.path())) return "the path (after percent-decoding)";
  for (const auto& [name, value] : req.params()) {
    if (api::first_invalid_utf8(name)) return "a query parameter's name";
    if (api::first_invalid_utf8(value)) return "query parameter " + name;
  }
  for (const auto& [name, value] : req.headers())
    if (api::first_invalid_utf8(value)) return "header " + name;
  return {};
}

void set_problem(HttpResponse& res, const api::Problem& p) {
  const api::Response r = api::problem_response(p);
  res.status = r.status;
  res.set_body(r.body, r.content_type);
}

// A request nothing is routed to. One segment after /v1/aircraft/ as sent
// (before percent-decoding, so "..%2F" is one) names an aircraft this server
// does not have.
api::Problem no_route(const HttpRequest& req) {
  const std::string path = api::quoted_for_message(req.path());
  const std::string aircraft = "/v1/aircraft/";
  const std::string raw = req.target().substr(0, req.target().find('?'));
  if (raw.rfind(aircraft, 0) == 0 && raw.size() > aircraft.size() &&
      raw.find('/', aircraft.size()) == std::string::npos)
    return api::Problem(404, "unknown-aircraft", "Unknown aircraft id",
                        "no aircraft is stored under " + path + " (an aircraft id is one path segment)");
  return api::Problem(404, "not-found", "No such route",
                      "nothing is served at " + path + " (the API is under /v1; see /openapi.yaml)");
}

bool is_text(std::string_view type) {
  return type.rfind("text/", 0) == 0 || type.rfind("application/json", 0) == 0 ||
         type.rfind("application/yaml", 0) == 0 || type.find("javascript") != std::string_view::npos ||
         type.find("+json") != std::string_view::npos || type.find("svg") != std::string_view::npos;
}

}  // namespace

HttpServer::HttpServer(const ServerConfig& config, api::Service& service, std::shared_ptr<spdlog::logger> log)
    : config_(config),
      service_(service),
      log_(std::move(log)),
      compression_(config.compression_cache_bytes),
      keep_alive_headers_("Keep-Alive: timeout=" +
                          std::to_string(std::chrono::duration_cast<std::chrono::seconds>(config.keep_alive_timeout).count()) +
                          "\r\n"),
      request_id_seed_(random_seed()) {
  FrontConfig front;
  front.framing.max_body_bytes = config.max_body_bytes;
  front.workers = static_cast<unsigned>(threads_or_per_core(config.threads, 2));
  front.grid_workers = static_cast<unsigned>(threads_or_per_core(config.grid_threads, 1));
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
  front_.reset();  // joins the workers
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

// One request, start to end: its id, its answer (the route's, or the
// problem that stopped it), the security headers, the bytes of the answer,
// its metrics and its log line. Nothing it calls may end the worker: what
// throws becomes a 500, logged.
bool HttpServer::handle(const FramedRequest& framed, std::string& out) {
  const auto start = Clock::now();
  ++in_flight_;
  const HttpRequest req(framed);
  HttpResponse res;
  std::string route = "unmatched";
  const std::string given = req.header("X-Request-Id");
  const std::string request_id =
      valid_request_id(given) ? given : request_id_of(request_id_seed_, requests_numbered_++);
  res.set_header("X-Request-Id", request_id);
  try {
    respond(req, framed.head.accept_encoding, res, route);
  } catch (const api::Problem& p) {
    set_problem(res, p);
  } catch (...) {
    std::string what = "unknown exception";
    try {
      throw;
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    try {
      log_->error("unhandled exception: {}", api::quoted_for_message(what, 2000));
      res = HttpResponse{};
      res.set_header("X-Request-Id", request_id);
      set_problem(res, api::Problem(500, "internal", "Internal error",
                                    "the server failed on this request; it has been logged"));
    } catch (...) {
      res.status = 500;
      res.body.clear();
    }
  }
  const bool keep_alive = !framed.last && !req.closes_connection();
  bool written = false;
  try {
    for (const auto& [name, value] : security_headers) res.headers.emplace_back(name, value);
    const std::string_view connection = !keep_alive     ? std::string_view("Connection: close\r\n")
                                        : req.http_1_0() ? std::string_view("Connection: keep-alive\r\n")
                                                         : std::string_view(keep_alive_headers_);
    append_response(out, res, req.method() == "HEAD", connection);
    written = true;
  } catch (...) {
    out.clear();
  }
  --in_flight_;
  try {
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    metrics_.record(route, req.method(), res.status, seconds);
    log_request(*log_, req.method(), req.path(), res.status, seconds, request_id, route);
  } catch (...) {
  }
  return written && keep_alive;
}

// The answer to a well-framed request: refused when its text is not UTF-8,
// when no route has its path, or when the route does not take its method
// (OPTIONS answers which do); else the route's handler. `route` becomes the
// path template matched, for the metrics and the log.
void HttpServer::respond(const HttpRequest& req, std::string_view accept_encoding, HttpResponse& res,
                         std::string& route) {
  if (const std::string where = invalid_text(req); !where.empty())
    throw api::Problem(400, "invalid-utf8", "The request holds text that is not UTF-8", where + " is not valid UTF-8");
  const PathMatch match = match_path(req.path());
  if (match.path_template.empty()) throw no_route(req);
  route = match.path_template;
  const std::string method = req.method() == "HEAD" ? "GET" : req.method();
  const RouteEntry* entry = method == "GET" ? match.get : method == "POST" ? match.post : nullptr;
  if (!entry) {
    res.set_header("Allow", match.allow);
    if (req.method() == "OPTIONS") {
      res.status = 204;
      return;
    }
    throw api::Problem(405, "method-not-allowed", "Method not allowed",
                       req.method() + " is not allowed on " + api::quoted_for_message(req.path()) +
                           "; allowed: " + match.allow);
  }
  if (entry->body != BodyKind::none) require_media_type(req, entry->body);
  RouteContext context{service_, *this};
  const api::Response r = entry->handler(context, Call{req, req.body(), entry->by_id ? match.id : ""});
  res.status = r.status;
  for (const auto& [name, value] : r.headers) res.set_header(name, value);
  if (!r.content_type.empty()) set_body(res, r, accepted_coding(accept_encoding));
}

std::string HttpServer::refusal(const Refusal& r) {
  const std::string id = request_id_of(request_id_seed_, requests_numbered_++);
  HttpResponse res;
  res.status = r.error.status;
  res.set_body(api::problem_response(api::Problem(r.error.status, r.error.type, r.error.title, r.error.detail)).body,
               "application/problem+json");
  res.set_header("X-Request-Id", id);
  if (r.retry_after_s > 0) res.set_header("Retry-After", std::to_string(r.retry_after_s));
  for (const auto& [name, value] : security_headers) res.headers.emplace_back(name, value);
  std::string out;
  append_response(out, res, false, "Connection: close\r\n");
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

bool HttpServer::grid(const RequestHead& head) const { return lane_of(head.method, head.path()) == Lane::grid; }

void HttpServer::tick() {
  try {
    log_->flush();
  } catch (...) {
  }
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

// Text answers go compressed in the coding the client accepts, at the level
// their size calls for (response_encoding.hpp), from the compression cache
// when the same answer went before; each says it varies with Accept-Encoding.
void HttpServer::set_body(HttpResponse& res, const api::Response& r, ContentCoding coding) {
  const bool text = is_text(r.content_type);
  if (text) res.set_header("Vary", "Accept-Encoding");
  if (text && coding != ContentCoding::identity && r.body.size() >= min_compressed_bytes) {
    auto compressed = compression_.compressed(r.body, coding, r.solved_now);
    if (!compressed->empty() && compressed->size() < r.body.size()) {
      res.set_header("Content-Encoding", coding_name(coding));
      res.set_header("Content-Type", r.content_type);
      res.shared_body = std::move(compressed);
      return;
    }
  }
  res.set_body(r.body, r.content_type);
}

// The listening socket on the configured address (SO_REUSEADDR, so that a
// restart binds at once; not SO_REUSEPORT, which would let a second server
// bind the same port and silently take half its connections).
int HttpServer::bind() {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port_text = std::to_string(config_.port);
  if (getaddrinfo(config_.host.empty() ? nullptr : config_.host.c_str(), port_text.c_str(), &hints, &found) != 0)
    return -1;
  int fd = -1;
  for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, 1024) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(found);
  if (fd < 0) return -1;
  sockaddr_storage bound{};
  socklen_t length = sizeof bound;
  getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  const int port = bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port)
                                               : ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  listen_fd_ = fd;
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
