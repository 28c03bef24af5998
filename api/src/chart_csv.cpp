// Chart answers as CSV (RFC 4180), for spreadsheets: one row per curve
// point, or one per curve's weight limits.
#include <string>
#include <vector>

#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"

namespace milstol::api {
namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its
// quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const json& member_or_null(const json& j, const char* key) {
  static const json null_value;
  if (!j.is_object()) return null_value;
  const auto it = j.find(key);
  return it == j.end() ? null_value : *it;
}

// A cell from a JSON value: strings as they are, numbers as the JSON writes
// them, null or absent empty.
std::string csv_cell(const json& parent, const char* key) {
  if (!parent.is_object()) return "";
  const auto it = parent.find(key);
  if (it == parent.end() || it->is_null()) return "";
  return csv_field(it->is_string() ? it->get<std::string>() : dump_text(*it));
}

std::string csv_row(const std::vector<std::string>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out + "\r\n";
}

}  // namespace

std::string chart_points_csv(const json& curves) {
  std::string out = csv_row({"runway_altitude_ft", "day", "temperature_F", "weight_lb", "takeoff_status",
                             "balanced_field_length_ft", "v1_kt", "vr_kt", "vlof_kt", "landing_status",
                             "total_landing_distance_ft", "approach_speed_kt"});
  for (const json& curve : curves) {
    const std::string altitude = csv_cell(curve, "runway_altitude_ft");
    const std::string day = csv_cell(member_or_null(curve, "atmosphere"), "day");
    const std::string temperature = csv_cell(member_or_null(curve, "atmosphere"), "temperature_F");
    for (const json& p : member_or_null(curve, "points")) {
      const json& t = member_or_null(p, "takeoff");
      const json& l = member_or_null(p, "landing");
      out += csv_row({altitude, day, temperature, csv_cell(p, "weight_lb"), csv_cell(t, "status"),
                      csv_cell(t, "balanced_field_length_ft"), csv_cell(t, "v1_kt"), csv_cell(t, "vr_kt"),
                      csv_cell(t, "vlof_kt"), csv_cell(l, "status"), csv_cell(l, "total_distance_ft"),
                      csv_cell(l, "approach_speed_kt")});
    }
  }
  return out;
}

std::string chart_weight_limits_csv(const json& curves) {
  std::string out = csv_row({"runway_altitude_ft", "day", "temperature_F", "takeoff_limit_status",
                             "takeoff_weight_lb", "takeoff_binding_constraint", "landing_limit_status",
                             "landing_weight_lb", "landing_binding_constraint"});
  for (const json& curve : curves) {
    const json& t = member_or_null(curve, "takeoff_weight_limit");
    const json& l = member_or_null(curve, "landing_weight_limit");
    out += csv_row({csv_cell(curve, "runway_altitude_ft"), csv_cell(member_or_null(curve, "atmosphere"), "day"),
                    csv_cell(member_or_null(curve, "atmosphere"), "temperature_F"), csv_cell(t, "status"), csv_cell(t, "weight_lb"),
                    csv_cell(t, "binding_constraint"), csv_cell(l, "status"), csv_cell(l, "weight_lb"),
                    csv_cell(l, "binding_constraint")});
  }
  return out;
}

}  // namespace milstol::api
