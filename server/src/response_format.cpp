#include "response_format.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "milstol/api/problem.hpp"
#include "milstol/api/text.hpp"
#include "text_lists.hpp"

namespace milstol::server {
namespace {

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
  for (const auto& [type, q] : weighted_items(req.header("Accept"))) {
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
