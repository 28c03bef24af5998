#include "told_wire.hpp"

#include "field_wire.hpp"
#include "milstol/api/wire.hpp"
#include "milstol/input_fields.hpp"
#include "runway_wire.hpp"
#include "wire_number.hpp"

namespace milstol::api {
namespace {

using nlohmann::json;
using detail::number;

json to_json(const CardSpeed& s) { return {{"kt", number(s.kt)}, {"card_kt", number(s.card_kt)}}; }
json to_json(const CardDistance& d) { return {{"ft", number(d.ft)}, {"card_ft", number(d.card_ft)}}; }

json to_json(const RefusalSpeed& r) {
  return {{"status", milstol::to_string(r.status)},
          {"speed", to_json(r.speed)},
          {"accelerate_stop_distance_ft", number(r.accelerate_stop_distance_ft)},
          {"available_ft", number(r.available_ft)},
          {"stop_time_s", number(r.stop_time_s)}};
}

// A go or an energy with no speed (the status says why) has none written.
bool has_speed(GoStatus s) { return s == GoStatus::found || s == GoStatus::from_brake_release; }
bool has_speed(BrakeEnergyStatus s) { return s != BrakeEnergyStatus::not_given; }

json to_json(const MinimumGoSpeed& g) {
  return {{"status", milstol::to_string(g.status)},
          {"speed", has_speed(g.status) ? to_json(g.speed) : json(nullptr)},
          {"go_distance_ft", has_speed(g.status) ? number(g.go_distance_ft) : json(nullptr)},
          {"available_ft", number(g.available_ft)},
          {"to_screen", g.to_screen}};
}

json to_json(const BrakeEnergySpeed& b) {
  if (!has_speed(b.status)) return {{"status", milstol::to_string(b.status)}, {"speed", nullptr}};
  return {{"status", milstol::to_string(b.status)},
          {"speed", to_json(b.speed)},
          {"energy_per_brake_ft_lb", number(b.energy_per_brake_ft_lb)},
          {"limit_per_brake_ft_lb", number(b.limit_per_brake_ft_lb)},
          {"braked_wheels", b.braked_wheels},
          {"energy_at_vmcg_per_brake_ft_lb", number(b.energy_at_vmcg_per_brake_ft_lb)}};
}

json to_json(const DecisionSpeed& d) {
  const bool exists = d.status == DecisionStatus::exists;
  return {{"status", milstol::to_string(d.status)},
          {"s1", exists ? to_json(d.s1) : json(nullptr)},
          {"lower", to_json(d.lower)},
          {"upper", to_json(d.upper)},
          {"lower_set_by", milstol::to_string(d.lower_set_by)},
          {"upper_set_by", milstol::to_string(d.upper_set_by)},
          {"shortfall_kt", number(d.shortfall_kt)}};
}

json to_json(const ToldTakeoff& t) {
  json j{{"status", milstol::to_string(t.status)},
         {"vmcg", to_json(t.vmcg)},
         {"vmca", to_json(t.vmca)},
         {"critical_engine_failure_speed", to_json(t.critical_engine_failure_speed)},
         {"rotation_speed", to_json(t.rotation_speed)},
         {"liftoff_speed", to_json(t.liftoff_speed)},
         {"climb_out_speed", to_json(t.climb_out_speed)},
         {"critical_field_length", to_json(t.critical_field_length)},
         {"critical_field_length_check", distance_check_json(t.critical_field_length_check)},
         {"refusal", to_json(t.refusal)},
         {"minimum_go", to_json(t.minimum_go)},
         {"brake_energy", to_json(t.brake_energy)},
         {"decision", to_json(t.decision)},
         {"acceleration_check", nullptr},
         {"tire_speed", nullptr},
         {"engine_out_climb",
          {{"speed_kt", number(t.engine_out_climb.speed_kt)},
           {"gradient_percent", number(t.engine_out_climb.gradient_percent)},
           {"climb_rate_fpm", number(t.engine_out_climb.climb_rate_fpm)},
           {"climbs", t.engine_out_climb.climbs}}},
         {"screen_height_ft", number(t.screen_height_ft)},
         {"all_engines_ground_run", to_json(t.all_engines_ground_run)},
         {"all_engines_to_screen", t.all_engines_reached_screen ? to_json(t.all_engines_to_screen) : json(nullptr)},
         {"engine_out_to_liftoff", t.engine_out_to_liftoff ? to_json(*t.engine_out_to_liftoff) : json(nullptr)},
         {"reference_zero", t.reference_zero ? to_json(*t.reference_zero) : json(nullptr)}};
  if (t.acceleration_check)
    j["acceleration_check"] = {{"speed_kt", number(t.acceleration_check->speed_kt)},
                               {"distance", to_json(t.acceleration_check->distance)},
                               {"time_s", number(t.acceleration_check->time_s)}};
  if (t.tire_speed)
    j["tire_speed"] = {{"ground_speed_kt", number(t.tire_speed->ground_speed_kt)},
                       {"limit_kt", number(t.tire_speed->limit_kt)},
                       {"within", t.tire_speed->within}};
  return j;
}

json to_json(const ToldLanding& l) {
  return {{"status", milstol::to_string(l.status)},
          {"weight_lb", number(l.weight_lb)},
          {"approach_speed", to_json(l.approach_speed)},
          {"touchdown_speed", to_json(l.touchdown_speed)},
          {"air_distance", to_json(l.air_distance)},
          {"ground_distance", to_json(l.ground_distance)},
          {"total_distance", to_json(l.total_distance)},
          {"total_check", distance_check_json(l.total_check)},
          {"against_declared_lda", l.against_declared_lda},
          {"go_around_climb_rate_obstacle_fpm", number(l.go_around_climb_rate_obstacle_fpm)},
          {"go_around_climb_rate_touchdown_fpm", number(l.go_around_climb_rate_touchdown_fpm)}};
}

}  // namespace

ToldRules read_told_rules(ObjectReader& r) {
  ToldRules rules;
  if (!r.has("takeoff_rules")) throw invalid_field("/takeoff_rules", "is required (at least \"vmcg_kt\")");
  rules.takeoff = parse_takeoff_rules(r.raw("takeoff_rules"), "/takeoff_rules");
  if (r.has("landing_rules")) rules.landing = parse_landing_rules(r.raw("landing_rules"), "/landing_rules");
  if (r.has("landing_weight_lb")) rules.landing_weight_lb = r.required_number("landing_weight_lb");
  rules.go_to_screen = r.boolean("go_to_screen", false);
  return rules;
}

void write_told_rules(json& j, const ToldRules& rules) {
  json takeoff = to_json(rules.takeoff);
  if (!takeoff.contains("screen_height_ft")) takeoff["screen_height_ft"] = military_screen_height_ft;
  j["takeoff_rules"] = std::move(takeoff);
  if (rules.landing) j["landing_rules"] = to_json(*rules.landing);
  if (rules.landing_weight_lb) j["landing_weight_lb"] = *rules.landing_weight_lb;
  j["go_to_screen"] = rules.go_to_screen;
}

json to_json(const ToldCard& card) {
  json warnings = json::array();
  for (const Warning& w : card.warnings) warnings.push_back(api::to_json(w));
  json j{{"status", milstol::to_string(card.status)},
         {"weight_lb", number(card.weight_lb)},
         {"takeoff", to_json(card.takeoff)},
         {"warnings", std::move(warnings)},
         {"equation_evaluations", card.equation_evaluations}};
  if (card.landing) j["landing"] = to_json(*card.landing);
  if (card.runway) j["runway"] = runway_report_json(*card.runway);
  return j;
}

json to_json(const ToldWeightLimit& w) {
  const bool has_weight = w.status != WeightLimitStatus::none_fits && w.weight_lb > 0.0;
  json limits = json::array();
  for (BindingConstraint b : w.binding_limits) limits.push_back(milstol::to_string(b));
  json j{{"status", milstol::to_string(w.status)},
         {"weight_lb", has_weight ? json(w.weight_lb) : json(nullptr)},
         {"binding_constraint", milstol::to_string(w.binding)},
         {"binding_limits", std::move(limits)},
         {"lower_bound", w.lower_bound ? json(milstol::to_string(*w.lower_bound)) : json(nullptr)},
         {"upper_bound", w.upper_bound ? json(milstol::to_string(*w.upper_bound)) : json(nullptr)},
         {"next_weight_lb", w.next_weight_lb > 0.0 ? json(w.next_weight_lb) : json(nullptr)},
         {"next_critical_field_length_ft",
          w.next_weight_lb > 0.0 && w.next_distance_ft > 0.0 ? number(w.next_distance_ft) : json(nullptr)},
         {"solver_runs", w.solver_runs}};
  if (w.binding == BindingConstraint::solver_status) j["binding_status"] = w.binding_status;
  return j;
}

void read_brakes_and_tires(ObjectReader& r, AircraftDefinition& a) {
  a.brakes_and_tires = read_object<BrakesAndTires>(
      r, "brakes_and_tires", [](ObjectReader& rb, BrakesAndTires& b) { read_fields(rb, b, input::brakes_and_tires_fields()); });
}

void write_brakes_and_tires(json& j, const AircraftDefinition& a) {
  if (a.brakes_and_tires) j["brakes_and_tires"] = fields_json(*a.brakes_and_tires, input::brakes_and_tires_fields());
}

}  // namespace milstol::api
