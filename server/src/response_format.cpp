#include "response_format.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "milstol/api/problem.hpp"
#include "milstol/api/text.hpp"

namespace milstol::server {
namespace {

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

// Whether the request asks for the route's other format than JSON.
bool other_format(const HttpRequest& req, const std::string& name, const std::string& media_type) {
  if (req.has_param("format")) {
    const std::string format = req.param("format");
    if (format != "json" && format != name)
      throw invalid_query("?format=" + api::quoted_for_message(format) + ": must be json or " + name);
    return format == name;
  }
  double other_q = 0.0, json_q = -1.0;
  for (const auto& [type, q] : accepted(req.header("Accept"))) {
    if (type == media_type) other_q = std::max(other_q, q);
    if (type == "application/json") json_q = std::max(json_q, q);
  }
  return other_q > 0.0 && other_q >= json_q;
}

}  // namespace

api::ChartFormat chart_format(const HttpRequest& req) {
  const bool csv = other_format(req, "csv", "text/csv");
  const std::string table = req.has_param("table") ? req.param("table") : "points";
  if (table != "points" && table != "weight-limits")
    throw invalid_query("?table=" + api::quoted_for_message(table) + ": must be points or weight-limits");
  if (!csv && table != "points")
    throw invalid_query("?table=" + api::quoted_for_message(table) + " is a CSV table: add format=csv (or send Accept: text/csv)");
  if (!csv) return api::ChartFormat::json;
  return table == "points" ? api::ChartFormat::csv_points : api::ChartFormat::csv_weight_limits;
}

api::ToldFormat told_format(const HttpRequest& req) {
  return other_format(req, "text", "text/plain") ? api::ToldFormat::text : api::ToldFormat::json;
}

}  // namespace milstol::server
