#include "runway_wire.hpp"

#include "field_wire.hpp"
#include "milstol/input_fields.hpp"
#include "wire_number.hpp"

namespace milstol::api {
namespace {

using nlohmann::json;
using detail::number;

constexpr size_t max_friction_points = 64;

WindFactors read_wind_factors(ObjectReader& r, WindFactors f) {
  read_fields(r, f, input::wind_factor_fields());
  return f;
}

json to_json(const WindComponents& w) {
  return {{"headwind_kt", number(w.headwind_kt)},
          {"crosswind_kt", number(w.crosswind_kt)},
          {"gust_headwind_kt", number(w.gust_headwind_kt)},
          {"gust_crosswind_kt", number(w.gust_crosswind_kt)}};
}

json to_json(const RunwayReport& r) {
  json j{{"pressure_altitude_ft", number(r.pressure_altitude_ft)},
         {"temperature_F", number(r.temperature_F)},
         {"slope_percent", number(r.slope_percent)},
         {"headwind_used_kt", number(r.headwind_used_kt)},
         {"headwind_is_true", r.headwind_is_true},
         {"braking_source", r.braking_source},
         {"braking_friction", number(r.braking_friction)},
         {"wet_braking_curve", r.wet_braking_curve},
         {"wet", r.wet}};
  if (r.wind) j["wind"] = to_json(*r.wind);
  if (r.crosswind_limit_kt) j["crosswind_limit_kt"] = number(*r.crosswind_limit_kt);
  if (r.crosswind_within_limit) j["crosswind_within_limit"] = *r.crosswind_within_limit;
  if (r.wet_braking_curve) {
    j["tire_pressure_psi"] = number(r.tire_pressure_psi);
    j["antiskid_efficiency"] = number(r.antiskid_efficiency);
  }
  json declared = json::object();
  if (r.takeoff_run_available_ft) declared["takeoff_run_available_ft"] = number(*r.takeoff_run_available_ft);
  if (r.takeoff_distance_available_ft) declared["takeoff_distance_available_ft"] = number(*r.takeoff_distance_available_ft);
  if (r.accelerate_stop_distance_available_ft)
    declared["accelerate_stop_distance_available_ft"] = number(*r.accelerate_stop_distance_available_ft);
  if (r.landing_distance_available_ft) declared["landing_distance_available_ft"] = number(*r.landing_distance_available_ft);
  if (!declared.empty()) j["declared_distances"] = std::move(declared);
  return j;
}

json to_json(const ScreenPoint& p) {
  return {{"height_ft", number(p.height_ft)},
          {"distance_ft", number(p.distance_ft)},
          {"time_s", number(p.time_s)},
          {"airspeed_kt", number(p.airspeed_kt)},
          {"climb_gradient_percent", number(p.climb_gradient_percent)}};
}

json to_json(const TakeoffPath& p) {
  json j{{"engine_out", p.engine_out},
         {"reached_screen", p.reached_screen},
         {"vr_kt", number(p.vr_kt)},
         {"liftoff_speed_kt", number(p.liftoff_speed_kt)},
         {"liftoff_distance_ft", number(p.liftoff_distance_ft)},
         {"liftoff_time_s", number(p.liftoff_time_s)},
         {"climb_attitude_deg", number(p.climb_attitude_deg)},
         {"screen", to_json(p.screen)}};
  if (p.engine_out) j["v1_kt"] = number(p.v1_kt);
  if (p.at_35_ft) j["at_35_ft"] = to_json(*p.at_35_ft);
  return j;
}

json to_json(const DistanceCheck& d) {
  return {{"required_ft", number(d.required_ft)}, {"available_ft", number(d.available_ft)}, {"fits", d.fits}};
}

json to_json(const SpeedMarginCheck& m) {
  return {{"speed_kt", number(m.speed_kt)},
          {"reference_stall_speed_kt", number(m.reference_stall_speed_kt)},
          {"stall_margin", number(m.stall_margin)},
          {"vmc_kt", number(m.vmc_kt)},
          {"vmc_margin", number(m.vmc_margin)},
          {"minimum_kt", number(m.minimum_kt)},
          {"meets_stall_margin", m.meets_stall_margin},
          {"meets_vmc_margin", m.meets_vmc_margin}};
}

json to_json(const Far25Takeoff& f) {
  json j{{"v1_choice", input::choice_name(input::v1_choice_field().choices, f.v1_choice)},
         {"v1_kt", number(f.v1_kt)},
         {"v1_bound", to_string(f.v1_bound)},
         {"balanced_v1_kt", number(f.balanced_v1_kt)},
         {"balanced_field_length_ft", number(f.balanced_field_length_ft)},
         {"balanced_v1_bound", to_string(f.balanced_v1_bound)},
         {"screen_height_ft", number(f.screen_height_ft)},
         {"reverse_thrust_credited", f.reverse_thrust_credited},
         {"v1_credit_ft", number(f.v1_credit_ft)},
         {"accelerate_stop",
          {{"engine_out_ft", number(f.accelerate_stop_engine_out_ft)},
           {"all_engines_ft", number(f.accelerate_stop_all_engines_ft)},
           {"distance_ft", number(f.accelerate_stop_distance_ft)},
           {"stop_engine_out_ft", number(f.stop_engine_out_ft)},
           {"stop_all_engines_ft", number(f.stop_all_engines_ft)}}},
         {"takeoff_distance",
          {{"engine_out_ft", number(f.takeoff_distance_engine_out_ft)},
           {"all_engines_factored_ft", number(f.takeoff_distance_all_engines_ft)},
           {"distance_ft", number(f.takeoff_distance_ft)}}},
         {"takeoff_run",
          {{"engine_out_ft", number(f.takeoff_run_engine_out_ft)},
           {"all_engines_factored_ft", number(f.takeoff_run_all_engines_ft)},
           {"distance_ft", number(f.takeoff_run_ft)}}},
         {"fits_declared_distances", f.fits_declared_distances},
         {"second_segment",
          {{"speed_kt", number(f.second_segment.speed_kt)},
           {"gradient_percent", number(f.second_segment.gradient_percent)},
           {"required_percent", number(f.second_segment.required_percent)},
           {"meets", f.second_segment.meets}}},
         {"v2", to_json(f.v2)}};
  if (f.dry_runway_takeoff_distance_ft) j["dry_runway_takeoff_distance_ft"] = number(*f.dry_runway_takeoff_distance_ft);
  if (f.v1_range)
    j["v1_range"] = {{"exists", f.v1_range->exists},
                     {"lowest_kt", number(f.v1_range->lowest_kt)},
                     {"highest_kt", number(f.v1_range->highest_kt)},
                     {"lowest_set_by", f.v1_range->lowest_set_by},
                     {"highest_set_by", f.v1_range->highest_set_by}};
  json checks = json::object();
  if (f.takeoff_run) checks["takeoff_run_available"] = to_json(*f.takeoff_run);
  if (f.takeoff_distance) checks["takeoff_distance_available"] = to_json(*f.takeoff_distance);
  if (f.accelerate_stop) checks["accelerate_stop_distance_available"] = to_json(*f.accelerate_stop);
  if (!checks.empty()) j["declared_distance_checks"] = std::move(checks);
  return j;
}

json to_json(const Far25Landing& f) {
  json j{{"screen_height_ft", number(f.screen_height_ft)},
         {"flare", f.flare},
         {"glide_distance_ft", number(f.glide_distance_ft)},
         {"flare_distance_ft", number(f.flare_distance_ft)},
         {"flare_time_s", number(f.flare_time_s)},
         {"touchdown_airspeed_kt", number(f.touchdown_airspeed_kt)},
         {"touchdown_sink_rate_fps", number(f.touchdown_sink_rate_fps)},
         {"landing_distance_ft", number(f.landing_distance_ft)},
         {"dry_landing_distance_ft", number(f.dry_landing_distance_ft)},
         {"operating_factor", number(f.operating_factor)},
         {"required_landing_distance_ft", number(f.required_landing_distance_ft)},
         {"reverse_thrust_credited", f.reverse_thrust_credited},
         {"vref", to_json(f.vref)}};
  if (f.landing_distance_available) j["landing_distance_available"] = to_json(*f.landing_distance_available);
  return j;
}

}  // namespace

json runway_report_json(const RunwayReport& r) { return to_json(r); }
json distance_check_json(const DistanceCheck& d) { return to_json(d); }

void read_runway_and_wind(ObjectReader& r, std::optional<Runway>& runway_out, std::optional<Wind>& wind_out) {
  runway_out = read_object<Runway>(r, "runway", [](ObjectReader& rr, Runway& runway) {
    read_fields(rr, runway, input::runway_fields());
    if (auto d = read_object<DeclaredDistances>(rr, "distances", [](ObjectReader& rd, DeclaredDistances& dd) {
          read_fields(rd, dd, input::declared_distance_fields());
        }))
      runway.distances = *d;
    runway.surface = read_object<Surface>(rr, "surface", [](ObjectReader& rs, Surface& s) {
      read_choice(rs, s, input::surface_condition_field());
      read_fields(rs, s, input::surface_fields());
    });
  });
  wind_out = read_object<Wind>(r, "wind", [](ObjectReader& rw, Wind& w) { read_fields(rw, w, input::wind_fields()); });
}

void write_runway_and_wind(json& j, const std::optional<Runway>& runway_in, const std::optional<Wind>& wind_in) {
  if (runway_in) {
    json runway = fields_json(*runway_in, input::runway_fields());
    runway["distances"] = fields_json(runway_in->distances, input::declared_distance_fields());
    if (runway_in->surface) {
      json surface = fields_json(*runway_in->surface, input::surface_fields());
      write_choice(surface, *runway_in->surface, input::surface_condition_field());
      runway["surface"] = std::move(surface);
    }
    j["runway"] = std::move(runway);
  }
  if (wind_in) j["wind"] = fields_json(*wind_in, input::wind_fields());
}

void read_environment(ObjectReader& r, Conditions& c) {
  read_runway_and_wind(r, c.runway, c.wind);
  c.field = read_object<FieldPressure>(r, "field", [](ObjectReader& rf, FieldPressure& f) {
    read_choice(rf, f, input::pressure_unit_field());
    read_fields(rf, f, input::field_pressure_fields());
  });
  c.temperature = read_object<Temperature>(r, "temperature", [](ObjectReader& rt, Temperature& t) {
    read_choice(rt, t, input::temperature_unit_field());
    read_fields(rt, t, input::temperature_fields());
  });
}

void write_environment(json& j, const Conditions& c) {
  write_runway_and_wind(j, c.runway, c.wind);
  if (c.field) {
    json field = fields_json(*c.field, input::field_pressure_fields());
    write_choice(field, *c.field, input::pressure_unit_field());
    j["field"] = std::move(field);
  }
  if (c.temperature) {
    json t = fields_json(*c.temperature, input::temperature_fields());
    write_choice(t, *c.temperature, input::temperature_unit_field());
    j["temperature"] = std::move(t);
  }
}

void read_rule_set(ObjectReader& r, TakeoffRules& t) {
  read_choice(r, t, input::takeoff_standard_field());
  if (auto f = read_object<WindFactors>(r, "wind_factors", [](ObjectReader& rf, WindFactors& w) {
        w = read_wind_factors(rf, w);
      }))
    t.wind_factors = *f;
  if (auto v1 = read_object<V1Selection>(r, "v1", [](ObjectReader& rv, V1Selection& v) {
        read_choice(rv, v, input::v1_choice_field());
        read_fields_only_with(rv, v, input::v1_choice_field(), V1Choice::given, input::v1_fields());
      }))
    t.v1 = *v1;
  t.rotation_speed = read_object<RotationSpeed>(r, "rotation_speed", [](ObjectReader& rs, RotationSpeed& s) {
    read_choice(rs, s, input::rotation_reference_field());
    read_fields(rs, s, input::rotation_speed_fields());
  });
}

void read_rule_set(ObjectReader& r, LandingRules& l) {
  read_choice(r, l, input::landing_standard_field());
  if (auto f = read_object<WindFactors>(r, "wind_factors", [](ObjectReader& rf, WindFactors& w) {
        w = read_wind_factors(rf, w);
      }))
    l.wind_factors = *f;
  l.flare = read_object<Flare>(r, "flare", [](ObjectReader& rf, Flare& f) { read_fields(rf, f, input::flare_fields()); });
}

void write_rule_set(json& j, const TakeoffRules& t) {
  write_choice(j, t, input::takeoff_standard_field());
  if (t.wind_factors) j["wind_factors"] = fields_json(*t.wind_factors, input::wind_factor_fields());
  if (t.v1.choice != V1Choice::balanced) {
    json v1;
    write_choice(v1, t.v1, input::v1_choice_field());
    if (t.v1.choice == V1Choice::given) write_fields(v1, t.v1, input::v1_fields());
    j["v1"] = std::move(v1);
  }
  if (t.rotation_speed) {
    json s = fields_json(*t.rotation_speed, input::rotation_speed_fields());
    write_choice(s, *t.rotation_speed, input::rotation_reference_field());
    j["rotation_speed"] = std::move(s);
  }
}

void write_rule_set(json& j, const LandingRules& l) {
  write_choice(j, l, input::landing_standard_field());
  if (l.wind_factors) j["wind_factors"] = fields_json(*l.wind_factors, input::wind_factor_fields());
  if (l.flare) j["flare"] = fields_json(*l.flare, input::flare_fields());
}

void read_surface_friction(ObjectReader& r, AircraftDefinition& a) {
  a.surface_friction = read_object<SurfaceFrictionData>(r, "surface_friction", [](ObjectReader& rs, SurfaceFrictionData& s) {
    read_fields(rs, s, input::surface_friction_fields());
    read_choice(rs, s, input::antiskid_field());
    s.rcr = rs.numbers("rcr", false, max_friction_points);
    s.rcr_braking_friction = rs.numbers("rcr_braking_friction", false, max_friction_points);
    s.rcam_braking_friction = rs.numbers("rcam_braking_friction", false, max_friction_points);
  });
}

void write_surface_friction(json& j, const AircraftDefinition& a) {
  if (!a.surface_friction) return;
  const SurfaceFrictionData& s = *a.surface_friction;
  json out = fields_json(s, input::surface_friction_fields());
  out["antiskid"] = input::choice_name(input::antiskid_field().choices, s.antiskid);
  out["rcr"] = s.rcr;
  out["rcr_braking_friction"] = s.rcr_braking_friction;
  out["rcam_braking_friction"] = s.rcam_braking_friction;
  j["surface_friction"] = std::move(out);
}

void write_runway_results(json& j, const TakeoffResult& r) {
  if (r.runway) j["runway"] = to_json(*r.runway);
  if (r.engine_out_path) j["engine_out_path"] = to_json(*r.engine_out_path);
  if (r.all_engines_path) j["all_engines_path"] = to_json(*r.all_engines_path);
  if (r.far25) j["far25"] = to_json(*r.far25);
}

void write_runway_results(json& j, const LandingResult& r) {
  if (r.runway) j["runway"] = to_json(*r.runway);
  if (r.far25) j["far25"] = to_json(*r.far25);
}

}  // namespace milstol::api
