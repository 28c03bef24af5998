#include "request_log.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "milstol/api/json_text.hpp"

namespace milstol::server {
namespace {

std::string timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(ms));
  return buffer;
}

}  // namespace

void log_request(spdlog::logger& log, const std::string& method, const std::string& path, int status,
                 double seconds, const std::string& request_id, const std::string& route) {
  if (!log.should_log(spdlog::level::info)) return;
  // Written straight, in the key order a json object writes (the same line
  // as building one and dumping it, at a fraction of the cost per request).
  api::JsonText line(256);
  line.begin_object()
      .member("duration_ms", seconds * 1000.0)
      .member("event", "request")
      .member("method", method)
      .member("path", path)
      .member("request_id", request_id)
      .member("route", route)
      .member("status", status)
      .member("time", timestamp())
      .end_object();
  log.info(line.finish());
}

void log_event(spdlog::logger& log, const std::string& event, const std::string& fields_json) {
  nlohmann::json line = nlohmann::json::parse(fields_json, nullptr, false);
  if (!line.is_object()) line = nlohmann::json::object();
  line["time"] = timestamp();
  line["event"] = event;
  log.info(line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  log.flush();  // rare, and what watches the log waits for them ("listening")
}

}  // namespace milstol::server
