#include "history_wire.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "wire_number.hpp"

namespace milstol::api {
namespace {

using nlohmann::json;

enum class Kind { segment, iteration, step, value };

struct Column {
  const char* name;
  const char* unit;
  double HistoryRow::*member = nullptr;  // for a value
  Kind kind = Kind::value;
};

constexpr Column columns[] = {
    {"segment", "", nullptr, Kind::segment},
    {"iteration", "", nullptr, Kind::iteration},
    {"integration_step", "", nullptr, Kind::step},
    {"time_s", "s", &HistoryRow::time_s},
    {"distance_ft", "ft", &HistoryRow::distance_ft},
    {"height_ft", "ft", &HistoryRow::height_ft},
    {"airspeed_kt", "kt", &HistoryRow::airspeed_kt},
    {"rate_of_climb_fpm", "ft/min", &HistoryRow::rate_of_climb_fpm},
    {"theta_deg", "deg", &HistoryRow::theta_deg},
    {"alpha_deg", "deg", &HistoryRow::alpha_deg},
    {"gamma_deg", "deg", &HistoryRow::gamma_deg},
    {"theta_dot_dps", "deg/s", &HistoryRow::theta_dot_dps},
    {"normal_accel_fps2", "ft/s2", &HistoryRow::normal_accel_fps2},
    {"tangential_accel_fps2", "ft/s2", &HistoryRow::tangential_accel_fps2},
    {"cl", "", &HistoryRow::cl},
    {"cd", "", &HistoryRow::cd},
    {"lift_lb", "lb", &HistoryRow::lift_lb},
    {"drag_lb", "lb", &HistoryRow::drag_lb},
    {"thrust_lb", "lb", &HistoryRow::thrust_lb},
    {"thrust_alpha_deg", "deg", &HistoryRow::thrust_alpha_deg},
    {"throttle", "", &HistoryRow::throttle},
    {"altitude_ft", "ft", &HistoryRow::altitude_ft},
    {"flap_deg", "deg", &HistoryRow::flap_deg},
    {"weight_lb", "lb", &HistoryRow::weight_lb},
};

// `v` to `digits` significant digits (17 leaves every double as it is).
json value(double v, int digits) {
  if (digits >= 17 || !std::isfinite(v)) return detail::number(v);
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return json(std::strtod(text, nullptr));
}

json cell(const HistoryRow& r, const Column& c, int digits) {
  switch (c.kind) {
    case Kind::segment: return r.segment;
    case Kind::iteration: return r.iteration;
    case Kind::step: return r.integration_step;
    case Kind::value: break;
  }
  return value(r.*c.member, digits);
}

// The rows kept: every printed condition, and with "all" the steps, one per
// interval within a segment (its first step always).
std::vector<const HistoryRow*> kept_rows(const std::vector<HistoryRow>& rows, const HistoryOptions& options) {
  std::vector<const HistoryRow*> kept;
  double last_kept_s = 0.0;
  int last_segment = -1;
  for (const HistoryRow& r : rows) {
    if (r.integration_step) {
      if (options.detail != HistoryDetail::all) continue;
      const bool new_segment = r.segment != last_segment;
      if (!new_segment && std::abs(r.time_s - last_kept_s) < options.interval_s) continue;
      last_kept_s = r.time_s;
      last_segment = r.segment;
    } else {
      last_segment = -1;
    }
    kept.push_back(&r);
  }
  return kept;
}

}  // namespace

json history_json(const std::vector<HistoryRow>& rows, const HistoryOptions& options, const json& segment_names) {
  const std::vector<const HistoryRow*> kept = kept_rows(rows, options);
  json names = json::array();
  for (const Column& c : columns) names.push_back(c.name);
  if (options.format == HistoryFormat::columns) {
    json units = json::array(), series = json::array();
    for (const Column& c : columns) {
      units.push_back(c.unit);
      json values = json::array();
      for (const HistoryRow* r : kept) values.push_back(cell(*r, c, options.digits));
      series.push_back(std::move(values));
    }
    return {{"columns", std::move(names)}, {"units", std::move(units)}, {"segments", segment_names},
            {"series", std::move(series)}};
  }
  json out_rows = json::array();
  for (const HistoryRow* r : kept) {
    json row = json::array();
    for (const Column& c : columns) row.push_back(cell(*r, c, options.digits));
    out_rows.push_back(std::move(row));
  }
  return {{"columns", std::move(names)}, {"segments", segment_names}, {"rows", std::move(out_rows)}};
}

}  // namespace milstol::api
