#include "history_wire.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "milstol/api/text.hpp"

namespace milstol::api {
namespace {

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

// `v` to `digits` significant digits (17 leaves every double as it is; a
// value the solver has none for is null).
void write_value(JsonText& out, double v, int digits) {
  if (digits < 17 && std::isfinite(v)) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    v = std::strtod(text, nullptr);
  }
  out.value(v);
}

void write_cell(JsonText& out, const HistoryRow& r, const Column& c, int digits) {
  switch (c.kind) {
    case Kind::segment: out.value(r.segment); return;
    case Kind::iteration: out.value(r.iteration); return;
    case Kind::step: out.value(r.integration_step); return;
    case Kind::value: write_value(out, r.*c.member, digits); return;
  }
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

void write_history(JsonText& out, const std::vector<HistoryRow>& rows, const HistoryOptions& options,
                   const nlohmann::json& segment_names) {
  const std::vector<const HistoryRow*> kept = kept_rows(rows, options);
  out.begin_object().key("columns").begin_array();
  for (const Column& c : columns) out.value(c.name);
  out.end_array();
  if (options.format == HistoryFormat::columns) {
    out.key("segments").raw(dump_text(segment_names));
    out.key("series").begin_array();
    for (const Column& c : columns) {
      out.begin_array();
      for (const HistoryRow* r : kept) write_cell(out, *r, c, options.digits);
      out.end_array();
    }
    out.end_array().key("units").begin_array();
    for (const Column& c : columns) out.value(c.unit);
    out.end_array().end_object();
    return;
  }
  out.key("rows").begin_array();
  for (const HistoryRow* r : kept) {
    out.begin_array();
    for (const Column& c : columns) write_cell(out, *r, c, options.digits);
    out.end_array();
  }
  out.end_array().key("segments").raw(dump_text(segment_names)).end_object();
}

}  // namespace milstol::api
