#pragma once
// One JSON line per request (spdlog does not escape messages, so the line is
// built with nlohmann and logged with a bare pattern).
#include <string>

namespace spdlog {
class logger;
}

namespace milstol::server {

void log_request(spdlog::logger& log, const std::string& method, const std::string& path, int status,
                 double seconds, const std::string& request_id, const std::string& route);
// Any other structured event: {"event": name, ...fields}.
void log_event(spdlog::logger& log, const std::string& event, const std::string& fields_json);

}  // namespace milstol::server
