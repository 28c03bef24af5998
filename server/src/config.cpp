#include "config.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <thread>

namespace milstol::server {
namespace {

long long parse_integer(const std::string& name, const std::string& text, long long lo, long long hi) {
  size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || v < lo || v > hi)
    throw std::invalid_argument(name + " must be a whole number from " + std::to_string(lo) + " to " +
                                std::to_string(hi) + " (got \"" + text + "\")");
  return v;
}

struct Setting {
  const char* flag;
  const char* env;
  const char* help;
  void (*apply)(ServerConfig&, const std::string& name, const std::string& value);
};

const Setting settings[] = {
    {"--host", "MILSTOL_HOST", "address to listen on (0.0.0.0)",
     [](ServerConfig& c, const std::string&, const std::string& v) { c.host = v; }},
    {"--port", "MILSTOL_PORT", "TCP port (8080)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.port = static_cast<int>(parse_integer(n, v, 0, 65535));
     }},
    {"--threads", "MILSTOL_THREADS", "workers for quick requests (one run each), each handling one whole request at a time (0: two per core)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.threads = static_cast<int>(parse_integer(n, v, 0, 4096));
     }},
    {"--grid-threads", "MILSTOL_GRID_THREADS", "workers for grids: matrices, decks, charts, weight limits, sensitivities, TOLD (0: one per core)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.grid_threads = static_cast<int>(parse_integer(n, v, 0, 4096));
     }},
    {"--max-body-bytes", "MILSTOL_MAX_BODY_BYTES", "largest request body (4194304)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.max_body_bytes = static_cast<size_t>(parse_integer(n, v, 1024, 1LL << 30));
     }},
    {"--max-in-flight", "MILSTOL_MAX_IN_FLIGHT", "requests queued or in progress before 503 (512)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.max_in_flight = static_cast<size_t>(parse_integer(n, v, 1, 1000000));
     }},
    {"--max-body-bytes-in-flight", "MILSTOL_MAX_BODY_BYTES_IN_FLIGHT", "request body bytes held at once before 503 (16777216)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.max_body_bytes_in_flight = static_cast<size_t>(parse_integer(n, v, 1024, 1LL << 34));
     }},
    {"--max-connections", "MILSTOL_MAX_CONNECTIONS", "open client connections before 503 (4096)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.max_connections = static_cast<size_t>(parse_integer(n, v, 1, 1000000));
     }},
    {"--header-timeout-ms", "MILSTOL_HEADER_TIMEOUT_MS", "time for a request's line and headers, from its first byte (10000)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.header_timeout = std::chrono::milliseconds(parse_integer(n, v, 1, 600000));
     }},
    {"--body-grace-ms", "MILSTOL_BODY_GRACE_MS", "time before a body must keep the minimum rate (5000)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.body_grace = std::chrono::milliseconds(parse_integer(n, v, 0, 600000));
     }},
    {"--min-body-bytes-per-s", "MILSTOL_MIN_BODY_BYTES_PER_S", "slowest average body rate after the grace (16384)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.min_body_bytes_per_s = static_cast<size_t>(parse_integer(n, v, 1, 1LL << 30));
     }},
    {"--compression-cache-bytes", "MILSTOL_COMPRESSION_CACHE_BYTES", "compressed answers kept (33554432)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.compression_cache_bytes = static_cast<size_t>(parse_integer(n, v, 0, 1LL << 40));
     }},
    {"--aircraft-cache-bytes", "MILSTOL_AIRCRAFT_CACHE_BYTES", "aircraft store size (67108864)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.service.aircraft_cache_bytes = static_cast<size_t>(parse_integer(n, v, 0, 1LL << 40));
     }},
    {"--result-cache-bytes", "MILSTOL_RESULT_CACHE_BYTES", "result cache size (67108864)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.service.result_cache_bytes = static_cast<size_t>(parse_integer(n, v, 0, 1LL << 40));
     }},
    {"--max-grid-cases", "MILSTOL_MAX_GRID_CASES", "largest matrix or deck (2000)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.service.max_grid_cases = static_cast<size_t>(parse_integer(n, v, 1, 1000000));
     }},
    {"--compute-deadline-ms", "MILSTOL_COMPUTE_DEADLINE_MS", "compute time per request (5000)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.service.compute_deadline = std::chrono::milliseconds(parse_integer(n, v, 1, 600000));
     }},
    {"--keep-alive-timeout-s", "MILSTOL_KEEP_ALIVE_TIMEOUT_S", "idle keep-alive connection lifetime (5)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       c.keep_alive_timeout = std::chrono::seconds(parse_integer(n, v, 1, 3600));
     }},
    {"--log-level", "MILSTOL_LOG_LEVEL", "trace, debug, info, warn, error, off (info)",
     [](ServerConfig& c, const std::string& n, const std::string& v) {
       static const std::string_view levels[] = {"trace", "debug", "info", "warn", "error", "off"};
       for (auto l : levels)
         if (v == l) {
           c.log_level = v;
           return;
         }
       throw std::invalid_argument(n + " must be trace, debug, info, warn, error or off");
     }},
    {"--static-dir", "MILSTOL_STATIC_DIR", "serve the web page from this folder (embedded copy)",
     [](ServerConfig& c, const std::string&, const std::string& v) { c.static_dir = v; }},
};

}  // namespace

int threads_or_per_core(int configured, int per_core) {
  return configured > 0 ? configured : per_core * static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string usage() {
  std::string text = "usage: milstol-server [options]\n";
  for (const Setting& s : settings)
    text += "  " + std::string(s.flag) + " VALUE   (" + s.env + ") " + s.help + "\n";
  return text;
}

ServerConfig load_config(int argc, char** argv) {
  ServerConfig c;
  for (const Setting& s : settings)
    if (const char* v = std::getenv(s.env)) s.apply(c, s.env, v);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const Setting* match = nullptr;
    std::string value;
    for (const Setting& s : settings) {
      const std::string flag = s.flag;
      if (arg == flag) {
        if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
        value = argv[++i];
        match = &s;
      } else if (arg.rfind(flag + "=", 0) == 0) {
        value = arg.substr(flag.size() + 1);
        match = &s;
      }
      if (match) break;
    }
    if (!match) throw std::invalid_argument("unknown option " + arg + "\n" + usage());
    match->apply(c, match->flag, value);
  }
  c.threads = threads_or_per_core(c.threads, 2);
  c.grid_threads = threads_or_per_core(c.grid_threads, 1);
  return c;
}

}  // namespace milstol::server
