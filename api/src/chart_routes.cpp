// The chart curves: POST /v1/charts (and by aircraft id), as JSON or CSV.
// A curve per runway altitude x atmosphere, each a summary per weight and,
// when a distance available is given, the weight limit against it.
#include "milstol/api/service.hpp"

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analysis_fields.hpp"
#include "case_results.hpp"
#include "grid_axes.hpp"
#include "milstol/api/text.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/errors.hpp"
#include "milstol/planner.hpp"
#include "parallel_for.hpp"
#include "service_state.hpp"
#include "spliced_json.hpp"

namespace milstol::api {
namespace {

// What a chart request asks for, read and checked.
struct ChartQuery {
  std::shared_ptr<const StoredAircraft> aircraft;
  Grid grid;  // one headwind; weights, altitudes, atmospheres and rules
  ChartRequest chart;
  size_t limits = 0;  // how many weight limits each curve has: 0, 1 or 2
  AccuracyOptions accuracy;
};

// A weight limit's distance available in a chart request, when given: it
// needs the rules of its phase.
std::optional<double> chart_distance(ObjectReader& r, const char* key, bool rules_given, const char* rules_key) {
  const double v = r.number(key, absent);
  if (std::isnan(v)) return std::nullopt;
  if (!rules_given) throw invalid_field(r.pointer_of(key), std::string("needs \"") + rules_key + "\"");
  return v;
}

ChartQuery read_chart_query(ServiceState& state, ObjectReader& r, const std::string& path_id) {
  ChartQuery q;
  q.aircraft = state.aircraft.resolve(r, path_id);
  q.grid = read_grid_axes(r, HeadwindInput::single);
  const Grid& g = q.grid;
  ChartRequest& chart = q.chart;
  chart.weights_lb = g.weights_lb;
  chart.headwind_kt = g.headwinds_kt.front();
  chart.takeoff_distance_available_ft =
      chart_distance(r, "runway_length_available_ft", g.takeoff.has_value(), "takeoff_rules");
  chart.landing_distance_available_ft =
      chart_distance(r, "landing_distance_available_ft", g.landing.has_value(), "landing_rules");
  q.limits = (chart.takeoff_distance_available_ft ? 1u : 0u) + (chart.landing_distance_available_ft ? 1u : 0u);
  if (q.limits > 0) {
    chart.min_weight_lb = r.required_number("min_weight_lb");
    chart.max_weight_lb = r.required_number("max_weight_lb");
  } else {
    for (const char* key : {"min_weight_lb", "max_weight_lb"})
      if (!std::isnan(r.number(key, absent)))
        throw invalid_field(r.pointer_of(key), "is only for a weight limit: give \"runway_length_available_ft\" or "
                                               "\"landing_distance_available_ft\"");
  }
  q.accuracy = read_accuracy(r);
  r.finish();
  return q;
}

// The checks that need the whole request: the format's needs, the size
// budget (a weight limit counts as chart_weight_limit_cases), the axes and
// the weight range.
void check_chart_query(const ChartQuery& q, ChartFormat format, size_t max_cases) {
  if (format == ChartFormat::csv_weight_limits && q.limits == 0)
    throw invalid_field("/runway_length_available_ft",
                        "the weight-limits table needs \"runway_length_available_ft\" or "
                        "\"landing_distance_available_ft\"");
  const size_t curve_count = q.grid.altitudes_ft.size() * q.grid.atmospheres.size();
  check_grid_size(q.grid.size() + chart_weight_limit_cases * q.limits * curve_count, max_cases,
                  q.limits == 0 ? ""
                                : " (each weight limit counts as " + std::to_string(chart_weight_limit_cases) + ")");
  validate_grid_axes(q.grid, HeadwindInput::single);
  const Conditions site{1000, 0, q.chart.headwind_kt, {}};
  if (q.limits > 0) {
    check_weight(q.chart.min_weight_lb, site, "/min_weight_lb");
    check_weight(q.chart.max_weight_lb, site, "/max_weight_lb");
  }
}

// The core's name for a distance available, as the request spells it (a
// complaint about "distance_available_ft" is about the one that is not > 0).
std::string available_pointer(const ChartRequest& chart) {
  return !chart.takeoff_distance_available_ft ? "/landing_distance_available_ft"
         : !chart.landing_distance_available_ft || !(*chart.takeoff_distance_available_ft > 0.0)
             ? "/runway_length_available_ft"
             : "/landing_distance_available_ft";
}

// The request's inputs common to every curve, as the answer repeats them
// (and as each curve's cache key holds them).
json chart_echo(const ChartQuery& q) {
  const ChartRequest& chart = q.chart;
  json echo{{"weights_lb", chart.weights_lb}, {"headwind_kt", chart.headwind_kt}};
  if (chart.takeoff_distance_available_ft) echo["runway_length_available_ft"] = *chart.takeoff_distance_available_ft;
  if (chart.landing_distance_available_ft)
    echo["landing_distance_available_ft"] = *chart.landing_distance_available_ft;
  if (q.limits > 0) {
    echo["min_weight_lb"] = chart.min_weight_lb;
    echo["max_weight_lb"] = chart.max_weight_lb;
  }
  return echo;
}

struct Curve {
  double altitude_ft;
  AtmosphereSpec atmosphere;
  std::shared_ptr<const std::string> text;  // the curve's JSON
};

// Counts the curve's runs; true when one was cut short by the deadline.
bool count_curve_runs(SolverCounters& counters, const ChartCurve& c) {
  bool cut = false;
  for (const ChartPoint& p : c.points) {
    if (p.takeoff) {
      counters.count(*p.takeoff);
      cut = cut || p.takeoff->status == TakeoffStatus::deadline_exceeded;
    }
    if (p.landing) {
      counters.count(*p.landing);
      cut = cut || p.landing->status == LandingStatus::deadline_exceeded;
    }
  }
  if (c.takeoff_limit) {
    counters.count_runs(Phase::takeoff, c.takeoff_limit->solver_runs);
    cut = cut || c.takeoff_limit->status == WeightLimitStatus::deadline_exceeded;
  }
  if (c.landing_limit) {
    counters.count_runs(Phase::landing, c.landing_limit->solver_runs);
    cut = cut || c.landing_limit->status == WeightLimitStatus::deadline_exceeded;
  }
  return cut;
}

// One curve solved by the core: its JSON, and whether it may be cached.
std::pair<std::string, bool> solve_curve(ServiceState& state, const ChartQuery& q, const ChartRequest& one,
                                         const RunContext& run) {
  const TakeoffRules* takeoff_rules = q.grid.takeoff ? &*q.grid.takeoff : nullptr;
  const LandingRules* landing_rules = q.grid.landing ? &*q.grid.landing : nullptr;
  const std::vector<ChartCurve> solved = [&] {
    try {
      return chart_curves(*q.aircraft->aircraft, one, takeoff_rules, landing_rules, run.options());
    } catch (const InvalidInput& e) {
      throw invalid_field(query_pointer(e.field(), available_pointer(q.chart), ""), e.rule());
    }
  }();
  if (solved.size() != 1)
    throw std::logic_error("chart_curves gave " + std::to_string(solved.size()) + " curves for one");
  const ChartCurve& c = solved.front();
  const bool cut = count_curve_runs(state.counters, c) || run.expired();
  return {dump_text(to_json(c, one)), !cut};
}

// Every curve, altitude outer as the core's chart_curves, each from the
// cache or solved on its own (so the answer is the same however many
// threads share the work).
std::vector<Curve> solve_curves(ServiceState& state, const ChartQuery& q, const json& echo, size_t* hits) {
  std::vector<Curve> curves;
  for (double h : q.grid.altitudes_ft)
    for (const AtmosphereSpec& atm : q.grid.atmospheres) curves.push_back({h, atm, nullptr});
  const std::string rules_json = (q.grid.takeoff ? dump_text(to_json(*q.grid.takeoff)) : "") + "\n" +
                                 (q.grid.landing ? dump_text(to_json(*q.grid.landing)) : "");
  const HistoryOptions no_history;
  const RunContext run{*q.aircraft, no_history, state.deadline(), q.accuracy};
  std::atomic<size_t> hit_count{0};
  parallel_for(curves.size(), state.threads(), [&](size_t i) {
    ChartRequest one = q.chart;
    one.runway_altitudes_ft = {curves[i].altitude_ft};
    one.atmospheres = {curves[i].atmosphere};
    json inputs = echo;
    inputs["runway_altitude_ft"] = curves[i].altitude_ft;
    inputs["atmosphere"] = to_json(curves[i].atmosphere);
    bool hit = false;
    curves[i].text = state.results.cached("chart-curve", q.aircraft->id, dump_text(inputs), rules_json,
                                          run.options_key(), &hit, [&] { return solve_curve(state, q, one, run); });
    hit_count += hit;
  });
  *hits = hit_count.load();
  return curves;
}

Response chart_csv(const std::vector<Curve>& curves, ChartFormat format) {
  json list = json::array();
  for (const Curve& c : curves) list.push_back(json::parse(*c.text));
  Response resp;
  resp.content_type = "text/csv; charset=utf-8; header=present";
  resp.body = format == ChartFormat::csv_points ? chart_points_csv(list) : chart_weight_limits_csv(list);
  resp.headers.emplace_back("Content-Disposition", "attachment; filename=\"milstol-chart.csv\"");
  return resp;
}

Response chart_json(const ChartQuery& q, json echo, const std::vector<Curve>& curves) {
  json head = std::move(echo);
  head.erase("weights_lb");  // each curve lists its points' weights
  head["aircraft_id"] = q.aircraft->id;
  head["accuracy"] = to_json(q.accuracy);
  if (q.grid.takeoff) head["takeoff_rules"] = to_json(*q.grid.takeoff);
  if (q.grid.landing) head["landing_rules"] = to_json(*q.grid.landing);
  std::string list = "[";
  for (size_t i = 0; i < curves.size(); ++i) list += (i ? "," : "") + *curves[i].text;
  list += "]";
  Response resp;
  resp.body = SplicedObject(head).add("curves", list).finish();
  return resp;
}

}  // namespace

Response Service::charts(std::string_view body, const std::string& path_id, ChartFormat format) {
  const json j = parse_request_body(body, state_->body_limits());
  ObjectReader r(j, "");
  const ChartQuery q = read_chart_query(*state_, r, path_id);
  check_chart_query(q, format, state_->config.max_grid_cases);
  json echo = chart_echo(q);
  size_t hits = 0;
  const std::vector<Curve> curves = solve_curves(*state_, q, echo, &hits);
  Response resp = format == ChartFormat::json ? chart_json(q, std::move(echo), curves) : chart_csv(curves, format);
  resp.headers.insert(resp.headers.begin(), {"X-Cache-Hits", std::to_string(hits)});
  return resp;
}

}  // namespace milstol::api
