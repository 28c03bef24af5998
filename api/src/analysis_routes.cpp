// The planner analyses over the wire: the field-length-limited weight, the
// sensitivities and the chart curves. Takeoff and landing share each route's
// code through their phase's traits.
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "milstol/api/text.hpp"
#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "request_body.hpp"
#include "service_impl.hpp"

namespace milstol::api {
namespace {

constexpr double absent = std::numeric_limits<double>::quiet_NaN();

struct TakeoffPhase {
  static constexpr Phase phase = Phase::takeoff;
  static constexpr const char* weight_limit_kind = "takeoff-weight-limit";
  static constexpr const char* sensitivities_kind = "takeoff-sensitivities";
  static constexpr const char* available_field = "runway_length_available_ft";
  static constexpr bool has_climb_rate = true;
  using Rules = TakeoffRules;
  static Rules read_rules(ObjectReader& r) {
    if (!r.has("rules")) throw invalid_field("/rules", "is required (at least \"vmcg_kt\")");
    return parse_takeoff_rules(r.raw("rules"), "/rules");
  }
  static TakeoffWeightLimit weight_limit(const Aircraft& a, const WeightLimitQuery& q, const Rules& rules,
                                         const SolveOptions& o) {
    return takeoff_weight_limit(a, q, rules, o);
  }
  static SensitivityReport sensitivities(const Aircraft& a, const Conditions& c, const Rules& rules,
                                         const SolveOptions& o, const SensitivitySteps& steps) {
    return takeoff_sensitivities(a, c, rules, o, steps);
  }
  static bool cut_short(const TakeoffResult& r) { return r.status == TakeoffStatus::deadline_exceeded; }
};

struct LandingPhase {
  static constexpr Phase phase = Phase::landing;
  static constexpr const char* weight_limit_kind = "landing-weight-limit";
  static constexpr const char* sensitivities_kind = "landing-sensitivities";
  static constexpr const char* available_field = "landing_distance_available_ft";
  static constexpr bool has_climb_rate = false;
  using Rules = LandingRules;
  static Rules read_rules(ObjectReader& r) {
    return r.has("rules") ? parse_landing_rules(r.raw("rules"), "/rules") : LandingRules{};
  }
  static LandingWeightLimit weight_limit(const Aircraft& a, const WeightLimitQuery& q, const Rules& rules,
                                         const SolveOptions& o) {
    return landing_weight_limit(a, q, rules, o);
  }
  static SensitivityReport sensitivities(const Aircraft& a, const Conditions& c, const Rules& rules,
                                         const SolveOptions& o, const SensitivitySteps& steps) {
    return landing_sensitivities(a, c, rules, o, steps);
  }
  static bool cut_short(const LandingResult& r) { return r.status == LandingStatus::deadline_exceeded; }
};

// The request field that the core's complaint about a weight-limit query
// names: `available_pointer` for its distance available, `conditions_pointer`
// for the conditions' fields.
std::string query_pointer(const std::string& field, const std::string& available_pointer,
                          const std::string& conditions_pointer) {
  if (field == "distance_available_ft") return available_pointer;
  if (field == "takeoff_distance_available_ft") return "/runway_length_available_ft";
  for (const char* own : {"landing_distance_available_ft", "min_weight_lb", "max_weight_lb", "weight_tolerance_lb",
                          "min_climb_rate_fpm"})
    if (field == own) return "/" + field;
  if (!conditions_pointer.empty() &&
      (field == "runway_altitude_ft" || field == "headwind_kt" || field.rfind("atmosphere", 0) == 0))
    return conditions_pointer + "/" + field;
  return "/" + field;
}

// A weight of the search range, checked as a weight of a run is.
void check_weight(double weight_lb, const Conditions& conditions, const std::string& pointer) {
  Conditions c = conditions;
  c.weight_lb = weight_lb;
  try {
    validate(c);
  } catch (const InvalidInput& e) {
    throw invalid_field(pointer, e.rule());
  }
}

// The head of a response with the cached analysis object's members spliced
// in without parsing them again.
Response spliced(const json& head, const std::string& analysis, bool hit) {
  Response r;
  r.body = dump_text(head);
  r.body.pop_back();
  r.body += "," + analysis.substr(1);
  r.headers.emplace_back("X-Cache", hit ? "hit" : "miss");
  return r;
}

template <typename P>
Response weight_limit_route(Service::Impl& impl, std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, {impl.config.max_json_depth, impl.config.max_json_values});
  ObjectReader r(j, "");
  const auto aircraft = impl.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  WeightLimitQuery q;
  q.conditions = parse_conditions_without_weight(r.raw("conditions"), "/conditions",
                                                 "is what this analysis finds; give min_weight_lb and max_weight_lb");
  const typename P::Rules rules = P::read_rules(r);
  q.distance_available_ft = r.required_number(P::available_field);
  q.min_weight_lb = r.required_number("min_weight_lb");
  q.max_weight_lb = r.required_number("max_weight_lb");
  if constexpr (P::has_climb_rate) {
    const double climb = r.number("min_climb_rate_fpm", absent);
    if (!std::isnan(climb)) q.min_climb_rate_fpm = climb;
  }
  q.weight_tolerance_lb = r.number("weight_tolerance_lb", q.weight_tolerance_lb);
  HistoryOptions history;
  if (r.has("options")) history = parse_history_options(r.raw("options"), "/options");
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  check_weight(q.min_weight_lb, q.conditions, "/min_weight_lb");
  check_weight(q.max_weight_lb, q.conditions, "/max_weight_lb");

  json query{{"conditions", to_json_without_weight(q.conditions)},
             {P::available_field, q.distance_available_ft},
             {"min_weight_lb", q.min_weight_lb},
             {"max_weight_lb", q.max_weight_lb},
             {"weight_tolerance_lb", q.weight_tolerance_lb}};
  if (q.min_climb_rate_fpm) query["min_climb_rate_fpm"] = *q.min_climb_rate_fpm;
  const json rules_json = to_json(rules);
  const Service::Impl::Request req{*aircraft, history, impl.deadline(), accuracy};
  bool hit = false;
  const auto analysis = impl.cached(P::weight_limit_kind, *aircraft, dump_text(query), dump_text(rules_json),
                                    req.options_key(), &hit, [&] {
    const auto w = [&] {
      try {
        return P::weight_limit(*aircraft->aircraft, q, rules, req.options());
      } catch (const InvalidInput& e) {
        throw invalid_field(query_pointer(e.field(), "/" + std::string(P::available_field), "/conditions"), e.rule());
      }
    }();
    impl.count_runs(P::phase, w.solver_runs);
    std::string text = dump_text(json{{"weight_limit", to_json(w, q.distance_available_ft)}});
    if (w.result) {
      text.pop_back();
      text += ",\"result\":" + dump_text(to_json(*w.result, history)) + "}";
    }
    const bool cut = w.status == WeightLimitStatus::deadline_exceeded || (w.result && P::cut_short(*w.result)) ||
                     req.expired();
    return std::pair(std::move(text), !cut);
  });
  json head = std::move(query);
  head["aircraft_id"] = aircraft->id;
  head["accuracy"] = to_json(accuracy);
  head["rules"] = rules_json;
  return spliced(head, *analysis, hit);
}

// The request field that the core's complaint about a sensitivity request
// names (its steps are "steps/altitude_ft" and so on).
std::string sensitivities_pointer(const std::string& field) {
  if (field == "steps/altitude_ft") return "/steps/runway_altitude_ft";
  if (field.rfind("steps/", 0) == 0) return "/" + field;
  return query_pointer(field, "", "/conditions");
}

template <typename P>
Response sensitivities_route(Service::Impl& impl, std::string_view body, const std::string& path_id) {
  const json j = parse_request_body(body, {impl.config.max_json_depth, impl.config.max_json_values});
  ObjectReader r(j, "");
  const auto aircraft = impl.resolve(r, path_id);
  if (!r.has("conditions")) throw invalid_field("/conditions", "is required");
  const Conditions conditions = parse_conditions(r.raw("conditions"), "/conditions");
  const typename P::Rules rules = P::read_rules(r);
  const SensitivitySteps steps =
      r.has("steps") ? parse_sensitivity_steps(r.raw("steps"), "/steps") : SensitivitySteps{};
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();

  json inputs{{"conditions", to_json(conditions)}, {"steps", to_json(steps)}};
  const json rules_json = to_json(rules);
  const HistoryOptions no_history;
  const Service::Impl::Request req{*aircraft, no_history, impl.deadline(), accuracy};
  bool hit = false;
  const auto analysis = impl.cached(P::sensitivities_kind, *aircraft, dump_text(inputs), dump_text(rules_json),
                                    req.options_key(), &hit, [&] {
    const SensitivityReport report = [&] {
      try {
        return P::sensitivities(*aircraft->aircraft, conditions, rules, req.options(), steps);
      } catch (const InvalidInput& e) {
        throw invalid_field(sensitivities_pointer(e.field()), e.rule());
      }
    }();
    impl.count_runs(P::phase, report.solver_runs);
    const bool cut = report.base_status == "deadline_exceeded" || req.expired();
    return std::pair(dump_text(to_json(report, P::phase)), !cut);
  });
  json head = std::move(inputs);
  head["aircraft_id"] = aircraft->id;
  head["accuracy"] = to_json(accuracy);
  head["rules"] = rules_json;
  return spliced(head, *analysis, hit);
}

// A weight limit's distance available in a chart request, when given: it
// needs the rules of its phase.
std::optional<double> chart_distance(ObjectReader& r, const char* key, bool rules_given, const char* rules_key) {
  const double v = r.number(key, absent);
  if (std::isnan(v)) return std::nullopt;
  if (!rules_given) throw invalid_field(r.pointer_of(key), std::string("needs \"") + rules_key + "\"");
  return v;
}

}  // namespace

Response Service::takeoff_weight_limit(std::string_view body, const std::string& path_id) {
  return weight_limit_route<TakeoffPhase>(*impl_, body, path_id);
}

Response Service::landing_weight_limit(std::string_view body, const std::string& path_id) {
  return weight_limit_route<LandingPhase>(*impl_, body, path_id);
}

Response Service::takeoff_sensitivities(std::string_view body, const std::string& path_id) {
  return sensitivities_route<TakeoffPhase>(*impl_, body, path_id);
}

Response Service::landing_sensitivities(std::string_view body, const std::string& path_id) {
  return sensitivities_route<LandingPhase>(*impl_, body, path_id);
}

Response Service::charts(std::string_view body, const std::string& path_id, ChartFormat format) {
  const json j = parse_request_body(body, {config_.max_json_depth, config_.max_json_values});
  ObjectReader r(j, "");
  const auto aircraft = impl_->resolve(r, path_id);
  const Grid g = read_grid_axes(r, HeadwindInput::single);
  ChartRequest chart;
  chart.weights_lb = g.weights_lb;
  chart.headwind_kt = g.headwinds_kt.front();
  chart.takeoff_distance_available_ft =
      chart_distance(r, "runway_length_available_ft", g.takeoff.has_value(), "takeoff_rules");
  chart.landing_distance_available_ft =
      chart_distance(r, "landing_distance_available_ft", g.landing.has_value(), "landing_rules");
  const size_t limits = (chart.takeoff_distance_available_ft ? 1u : 0u) + (chart.landing_distance_available_ft ? 1u : 0u);
  if (limits > 0) {
    chart.min_weight_lb = r.required_number("min_weight_lb");
    chart.max_weight_lb = r.required_number("max_weight_lb");
  } else {
    for (const char* key : {"min_weight_lb", "max_weight_lb"})
      if (!std::isnan(r.number(key, absent)))
        throw invalid_field(r.pointer_of(key), "is only for a weight limit: give \"runway_length_available_ft\" or "
                                               "\"landing_distance_available_ft\"");
  }
  const AccuracyOptions accuracy = read_accuracy(r);
  r.finish();
  if (format == ChartFormat::csv_weight_limits && limits == 0)
    throw invalid_field("/runway_length_available_ft",
                        "the weight-limits table needs \"runway_length_available_ft\" or "
                        "\"landing_distance_available_ft\"");
  const size_t curve_count = g.altitudes_ft.size() * g.atmospheres.size();
  check_grid_size(g.size() + chart_weight_limit_cases * limits * curve_count, config_.max_grid_cases,
                  limits == 0 ? ""
                              : " (each weight limit counts as " + std::to_string(chart_weight_limit_cases) + ")");
  validate_grid_axes(g, HeadwindInput::single);
  const Conditions site{1000, 0, chart.headwind_kt, {}};
  if (limits > 0) {
    check_weight(chart.min_weight_lb, site, "/min_weight_lb");
    check_weight(chart.max_weight_lb, site, "/max_weight_lb");
  }
  // The core's name for a distance available, as the request spells it (a
  // complaint about "distance_available_ft" is about the one that is not > 0).
  const std::string available_pointer =
      !chart.takeoff_distance_available_ft ? "/landing_distance_available_ft"
      : !chart.landing_distance_available_ft || !(*chart.takeoff_distance_available_ft > 0.0)
          ? "/runway_length_available_ft"
          : "/landing_distance_available_ft";

  json echo{{"weights_lb", chart.weights_lb}, {"headwind_kt", chart.headwind_kt}};
  if (chart.takeoff_distance_available_ft) echo["runway_length_available_ft"] = *chart.takeoff_distance_available_ft;
  if (chart.landing_distance_available_ft)
    echo["landing_distance_available_ft"] = *chart.landing_distance_available_ft;
  if (limits > 0) {
    echo["min_weight_lb"] = chart.min_weight_lb;
    echo["max_weight_lb"] = chart.max_weight_lb;
  }
  const std::string rules_json = (g.takeoff ? dump_text(to_json(*g.takeoff)) : "") + "\n" +
                                 (g.landing ? dump_text(to_json(*g.landing)) : "");
  struct Curve {
    double altitude_ft;
    AtmosphereSpec atmosphere;
    std::shared_ptr<const std::string> text;
  };
  std::vector<Curve> curves;
  for (double h : g.altitudes_ft)  // altitude outer, as the core's chart_curves
    for (const AtmosphereSpec& atm : g.atmospheres) curves.push_back({h, atm, nullptr});
  const HistoryOptions no_history;
  const Impl::Request req{*aircraft, no_history, impl_->deadline(), accuracy};
  const TakeoffRules* takeoff_rules = g.takeoff ? &*g.takeoff : nullptr;
  const LandingRules* landing_rules = g.landing ? &*g.landing : nullptr;
  std::atomic<size_t> hits{0};
  // One curve per call, each on its own (so the answer is the same however
  // many threads share the work).
  parallel_for(curves.size(), impl_->threads(), [&](size_t i) {
    ChartRequest one = chart;
    one.runway_altitudes_ft = {curves[i].altitude_ft};
    one.atmospheres = {curves[i].atmosphere};
    json inputs = echo;
    inputs["runway_altitude_ft"] = curves[i].altitude_ft;
    inputs["atmosphere"] = to_json(curves[i].atmosphere);
    bool hit = false;
    curves[i].text = impl_->cached("chart-curve", *aircraft, dump_text(inputs), rules_json, req.options_key(), &hit, [&] {
      const std::vector<ChartCurve> solved = [&] {
        try {
          return chart_curves(*aircraft->aircraft, one, takeoff_rules, landing_rules, req.options());
        } catch (const InvalidInput& e) {
          throw invalid_field(query_pointer(e.field(), available_pointer, ""), e.rule());
        }
      }();
      if (solved.size() != 1)
        throw std::logic_error("chart_curves gave " + std::to_string(solved.size()) + " curves for one");
      const ChartCurve& c = solved.front();
      bool cut = req.expired();
      for (const ChartPoint& p : c.points) {
        if (p.takeoff) {
          impl_->count(*p.takeoff);
          cut = cut || p.takeoff->status == TakeoffStatus::deadline_exceeded;
        }
        if (p.landing) {
          impl_->count(*p.landing);
          cut = cut || p.landing->status == LandingStatus::deadline_exceeded;
        }
      }
      if (c.takeoff_limit) {
        impl_->count_runs(Phase::takeoff, c.takeoff_limit->solver_runs);
        cut = cut || c.takeoff_limit->status == WeightLimitStatus::deadline_exceeded;
      }
      if (c.landing_limit) {
        impl_->count_runs(Phase::landing, c.landing_limit->solver_runs);
        cut = cut || c.landing_limit->status == WeightLimitStatus::deadline_exceeded;
      }
      return std::pair(dump_text(to_json(c, one)), !cut);
    });
    hits += hit;
  });

  Response resp;
  resp.headers.emplace_back("X-Cache-Hits", std::to_string(hits.load()));
  if (format != ChartFormat::json) {
    json list = json::array();
    for (const Curve& c : curves) list.push_back(json::parse(*c.text));
    resp.content_type = "text/csv; charset=utf-8; header=present";
    resp.body = format == ChartFormat::csv_points ? chart_points_csv(list) : chart_weight_limits_csv(list);
    resp.headers.emplace_back("Content-Disposition", "attachment; filename=\"milstol-chart.csv\"");
    return resp;
  }
  json head = std::move(echo);
  head.erase("weights_lb");  // each curve lists its points' weights
  head["aircraft_id"] = aircraft->id;
  head["accuracy"] = to_json(accuracy);
  if (g.takeoff) head["takeoff_rules"] = to_json(*g.takeoff);
  if (g.landing) head["landing_rules"] = to_json(*g.landing);
  resp.body = dump_text(head);
  resp.body.pop_back();
  resp.body += ",\"curves\":[";
  for (size_t i = 0; i < curves.size(); ++i) resp.body += (i ? "," : "") + *curves[i].text;
  resp.body += "]}";
  return resp;
}

}  // namespace milstol::api
