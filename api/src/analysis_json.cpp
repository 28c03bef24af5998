// The planner analyses' answers on the wire: weight limits, sensitivities
// and chart curves (their CSV is chart_csv.cpp).
#include <cmath>
#include <stdexcept>

#include "milstol/api/wire.hpp"
#include "wire_number.hpp"

namespace milstol::api {
namespace {

using detail::number;

// The names a phase's weight limit is written with.
struct LimitNames {
  const char* available;      // the distance searched against
  const char* distance;       // the run's distance at the weight found
  const char* next_distance;  // the same at the bracket's other end
};
constexpr LimitNames takeoff_limit_names{"runway_length_available_ft", "balanced_field_length_ft",
                                         "next_balanced_field_length_ft"};
constexpr LimitNames landing_limit_names{"landing_distance_available_ft", "total_distance_ft",
                                         "next_total_distance_ft"};

double distance_ft(const TakeoffResult& r) { return r.balanced_field_length_ft; }
double distance_ft(const LandingResult& r) { return r.total_distance_ft; }

// A weight or a distance of the search, null where there is none (the core
// writes 0: no weight is 0 lb, no run that found a solution is 0 ft long).
json positive_or_null(double v) { return std::isfinite(v) && v > 0.0 ? json(v) : json(nullptr); }

template <typename Limit>
json weight_limit_json(const Limit& w, double available_ft, const LimitNames& names) {
  const bool has_weight = w.status != WeightLimitStatus::none_fits && w.weight_lb > 0.0;
  const json at_weight = has_weight && w.result ? number(distance_ft(*w.result)) : json(nullptr);
  json j{{"status", milstol::to_string(w.status)},
         {"weight_lb", has_weight ? json(w.weight_lb) : json(nullptr)},
         {"binding_constraint", milstol::to_string(w.binding)},
         {names.available, available_ft},
         {names.distance, at_weight},
         {"margin_ft", at_weight.is_null() ? json(nullptr) : json(available_ft - at_weight.get<double>())},
         {"next_weight_lb", positive_or_null(w.next_weight_lb)},
         {names.next_distance, w.next_weight_lb > 0.0 ? positive_or_null(w.next_distance_ft) : json(nullptr)},
         {"distance_jumps", w.distance_jumps},
         {"solver_runs", w.solver_runs}};
  if (w.binding == BindingConstraint::solver_status) j["binding_status"] = w.binding_status;
  return j;
}

// How each variable of a sensitivity report is written.
struct SensitivityNames {
  const char* variable;  // the core's name, also the key
  const char* value;     // the derivative, in its unit
  const char* step;      // the step, in the variable's unit
};
constexpr SensitivityNames sensitivity_names[] = {
    {"weight", "ft_per_1000_lb", "step_lb"},
    {"runway_altitude", "ft_per_1000_ft", "step_ft"},
    {"temperature", "ft_per_deg_F", "step_deg_F"},
    {"headwind", "ft_per_kt", "step_kt"},
};

json takeoff_summary(const TakeoffResult& r) {
  return {{"status", milstol::to_string(r.status)},
          {"balanced_field_length_ft", number(r.balanced_field_length_ft)},
          {"v1_kt", number(r.v1_kt)},
          {"vr_kt", number(r.vr_kt)},
          {"vlof_kt", number(r.vlof_kt)},
          {"continued_distance_ft", number(r.continued_distance_ft)},
          {"aborted_distance_ft", number(r.aborted_distance_ft)}};
}

json landing_summary(const LandingResult& r) {
  return {{"status", milstol::to_string(r.status)},
          {"total_distance_ft", number(r.total_distance_ft)},
          {"approach_speed_kt", number(r.approach_speed_kt)},
          {"air_distance_ft", number(r.air_distance_ft)},
          {"ground_distance_ft", number(r.ground_distance_ft)}};
}

}  // namespace

json to_json(const TakeoffWeightLimit& w, double runway_length_available_ft) {
  return weight_limit_json(w, runway_length_available_ft, takeoff_limit_names);
}

json to_json(const LandingWeightLimit& w, double landing_distance_available_ft) {
  return weight_limit_json(w, landing_distance_available_ft, landing_limit_names);
}

json to_json(const SensitivityReport& s, Phase phase) {
  const char* distance = phase == Phase::takeoff ? takeoff_limit_names.distance : landing_limit_names.distance;
  json sensitivities = json::object();
  for (const Sensitivity& x : s.sensitivities) {
    const SensitivityNames* names = nullptr;
    for (const SensitivityNames& n : sensitivity_names)
      if (x.variable == n.variable) names = &n;
    if (!names) throw std::logic_error("a sensitivity of an unknown variable: " + x.variable);
    sensitivities[names->variable] = {{names->value, x.valid ? number(x.value) : json(nullptr)},
                                      {names->step, x.step},
                                      {"scheme", milstol::to_string(x.scheme)},
                                      {"valid", x.valid},
                                      {"spans_jump", x.spans_jump},
                                      {"jump_ft", number(x.jump_ft)},
                                      {"note", x.note}};
  }
  return {{"base",
           {{distance, s.base_valid ? number(s.base_value_ft) : json(nullptr)},
            {"status", s.base_status},
            {"valid", s.base_valid}}},
          {"sensitivities", std::move(sensitivities)},
          {"solver_runs", s.solver_runs}};
}

json to_json(const ChartCurve& c, const ChartRequest& request) {
  json points = json::array();
  for (const ChartPoint& p : c.points) {
    json point{{"weight_lb", p.weight_lb}};
    if (p.takeoff) point["takeoff"] = takeoff_summary(*p.takeoff);
    if (p.landing) point["landing"] = landing_summary(*p.landing);
    points.push_back(std::move(point));
  }
  json j{{"runway_altitude_ft", c.runway_altitude_ft}, {"atmosphere", to_json(c.atmosphere)}, {"points", points}};
  if (c.takeoff_limit && request.takeoff_distance_available_ft)
    j["takeoff_weight_limit"] = to_json(*c.takeoff_limit, *request.takeoff_distance_available_ft);
  if (c.landing_limit && request.landing_distance_available_ft)
    j["landing_weight_limit"] = to_json(*c.landing_limit, *request.landing_distance_available_ft);
  return j;
}

}  // namespace milstol::api
