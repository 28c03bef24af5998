// The planner analyses and the accuracy option at the service, without HTTP:
// the wire format, the defaults echoed, the pointers errors name, caching.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "milstol/api/service.hpp"
#include "milstol/api/wire.hpp"

using namespace milstol;
using namespace milstol::api;
using nlohmann::json;

namespace {

json sample_site() { return {{"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}}; }
json sample_conditions() {
  json c = sample_site();
  c["weight_lb"] = 135000;
  return c;
}
json takeoff_rules() { return {{"vmcg_kt", 65}, {"vmca_kt", 85}}; }
json landing_rules() { return {{"flap_deg", 50}, {"max_sink_rate_fps", 12}}; }

json takeoff_limit_request() {
  return {{"aircraft_id", Service::sample_aircraft_id},
          {"conditions", sample_site()},
          {"rules", takeoff_rules()},
          {"runway_length_available_ft", 2500},
          {"min_weight_lb", 100000},
          {"max_weight_lb", 160000}};
}
json landing_limit_request() {
  return {{"aircraft_id", Service::sample_aircraft_id},
          {"conditions", sample_site()},
          {"rules", landing_rules()},
          {"landing_distance_available_ft", 1400},
          {"min_weight_lb", 100000},
          {"max_weight_lb", 160000}};
}
json sensitivities_request() {
  return {{"aircraft_id", Service::sample_aircraft_id}, {"conditions", sample_conditions()}, {"rules", takeoff_rules()}};
}
json chart_request() {
  return {{"aircraft_id", Service::sample_aircraft_id},
          {"weights_lb", {120000, 135000}},
          {"runway_altitudes_ft", {0, 2500}},
          {"atmospheres", {{{"day", "standard"}}, {{"day", "hot"}}}},
          {"takeoff_rules", takeoff_rules()},
          {"landing_rules", landing_rules()},
          {"runway_length_available_ft", 2500},
          {"landing_distance_available_ft", 1400},
          {"min_weight_lb", 100000},
          {"max_weight_lb", 160000}};
}

std::string header(const Response& r, const std::string& name) {
  for (const auto& [k, v] : r.headers)
    if (k == name) return v;
  return "";
}

// The problem `call` throws: "status slug pointer".
std::string problem_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const Problem& p) {
    return std::to_string(p.status) + " " + p.type + " " + p.pointer;
  }
  return "no problem";
}

TEST(AccuracyWire, DefaultsAndEcho) {
  EXPECT_EQ(to_json(parse_accuracy(json::object(), "/accuracy")), (json{{"mode", "faithful"}}));
  const AccuracyOptions converged = parse_accuracy(json{{"mode", "converged"}}, "/accuracy");
  EXPECT_EQ(converged.mode, Accuracy::converged);
  EXPECT_EQ(converged.tolerance, 1e-8);
  EXPECT_EQ(to_json(converged), (json{{"mode", "converged"}, {"tolerance", 1e-8}}));
  EXPECT_EQ(parse_accuracy(json{{"mode", "converged"}, {"tolerance", 1e-10}}, "/a").tolerance, 1e-10);
}

TEST(AccuracyWire, RefusalsNameTheField) {
  const auto parse = [](const json& j) { return [j] { parse_accuracy(j, "/accuracy"); }; };
  EXPECT_EQ(problem_of(parse({{"mode", "faithful"}, {"tolerance", 1e-6}})), "422 invalid-field /accuracy/tolerance");
  EXPECT_EQ(problem_of(parse({{"tolerance", 1e-6}})), "422 invalid-field /accuracy/tolerance");  // faithful by default
  EXPECT_EQ(problem_of(parse({{"mode", "converged"}, {"tolerance", 1e-2}})), "422 invalid-field /accuracy/tolerance");
  EXPECT_EQ(problem_of(parse({{"mode", "converged"}, {"tolerance", 1e-13}})), "422 invalid-field /accuracy/tolerance");
  EXPECT_EQ(problem_of(parse({{"mode", "converged"}, {"tolerance", "tight"}})), "422 wrong-type /accuracy/tolerance");
  EXPECT_EQ(problem_of(parse({{"mode", "exact"}})), "422 invalid-field /accuracy/mode");
  EXPECT_EQ(problem_of(parse({{"mode", "converged"}, {"tol", 1e-6}})), "422 unknown-field /accuracy/tol");
  EXPECT_EQ(problem_of(parse(json::array())), "422 wrong-type /accuracy");
}

TEST(AnalysesWire, ConditionsWithoutWeightAndSteps) {
  const std::string rule = "is what this analysis finds";
  const Conditions c = parse_conditions_without_weight(sample_site(), "/conditions", rule);
  EXPECT_EQ(c.runway_altitude_ft, 2500);
  EXPECT_FALSE(to_json_without_weight(c).contains("weight_lb"));
  EXPECT_EQ(problem_of([&] { parse_conditions_without_weight(sample_conditions(), "/conditions", rule); }),
            "422 invalid-field /conditions/weight_lb");
  EXPECT_EQ(problem_of([&] { parse_conditions_without_weight(json{{"headwind_kt", 500}}, "/conditions", rule); }),
            "422 invalid-field /conditions/headwind_kt");

  const SensitivitySteps defaults = parse_sensitivity_steps(json::object(), "/steps");
  EXPECT_EQ(to_json(defaults), (json{{"weight_lb", 1000.0}, {"runway_altitude_ft", 500.0}, {"temperature_F", 5.0}, {"headwind_kt", 2.0}, {"runway_slope_percent", 0.5}, {"wind_speed_kt", 2.0}}));
  EXPECT_EQ(parse_sensitivity_steps(json{{"runway_altitude_ft", 250}}, "/steps").altitude_ft, 250);
  EXPECT_EQ(problem_of([] { parse_sensitivity_steps(json{{"headwind_kt", 0}}, "/steps"); }),
            "422 invalid-field /steps/headwind_kt");
  EXPECT_EQ(problem_of([] { parse_sensitivity_steps(json{{"temperature_F", -5}}, "/steps"); }),
            "422 invalid-field /steps/temperature_F");
}

TEST(AnalysesWire, ChartCsvQuotesAndLeavesEmptyCells) {
  const json curves = json::parse(R"([{"runway_altitude_ft":0.0,"atmosphere":{"day":"standard"},
    "points":[{"weight_lb":1.5,"landing":{"status":"a,\"b\"","total_distance_ft":null,"approach_speed_kt":70.25}}]}])");
  const std::string csv = chart_points_csv(curves);
  EXPECT_EQ(csv.substr(csv.find("\r\n") + 2), "0.0,standard,,1.5,,,,,,\"a,\"\"b\"\"\",,70.25\r\n");
  EXPECT_EQ(chart_weight_limits_csv(curves).substr(chart_weight_limits_csv(curves).find("\r\n") + 2),
            "0.0,standard,,,,,,,\r\n");
}

TEST(Accuracy, EchoedAndPartOfTheCacheKey) {
  Service s;
  json request = {{"aircraft_id", Service::sample_aircraft_id}, {"conditions", sample_conditions()},
                  {"rules", takeoff_rules()}};
  const Response faithful = s.takeoff(request.dump());
  EXPECT_EQ(json::parse(faithful.body)["accuracy"], (json{{"mode", "faithful"}}));
  request["accuracy"] = {{"mode", "converged"}};
  const Response converged = s.takeoff(request.dump());
  EXPECT_EQ(header(converged, "X-Cache"), "miss");  // not the faithful result
  EXPECT_EQ(json::parse(converged.body)["accuracy"], (json{{"mode", "converged"}, {"tolerance", 1e-8}}));
  EXPECT_EQ(header(s.takeoff(request.dump()), "X-Cache"), "hit");
  request["accuracy"]["tolerance"] = 1e-6;
  EXPECT_EQ(header(s.takeoff(request.dump()), "X-Cache"), "miss");
  request["accuracy"] = {{"mode", "faithful"}};
  EXPECT_EQ(header(s.takeoff(request.dump()), "X-Cache"), "hit");  // the explicit default is the default
  EXPECT_TRUE(faithful.solved_now);
  EXPECT_FALSE(s.takeoff(request.dump()).solved_now);

  const json matrix = {{"aircraft_id", Service::sample_aircraft_id},
                       {"weights_lb", {135000}},
                       {"landing_rules", json::object()},
                       {"accuracy", {{"mode", "converged"}, {"tolerance", 1e-7}}}};
  EXPECT_EQ(json::parse(s.matrix(matrix.dump()).body)["accuracy"], matrix["accuracy"]);
  json landing = {{"aircraft_id", Service::sample_aircraft_id}, {"conditions", sample_conditions()},
                  {"accuracy", {{"mode", "converged"}, {"tolerance", 1}}}};
  EXPECT_EQ(problem_of([&] { s.landing(landing.dump()); }), "422 invalid-field /accuracy/tolerance");
}

TEST(WeightLimit, EchoesTheDefaultsAndTheQuery) {
  Service s;
  const json r = json::parse(s.takeoff_weight_limit(takeoff_limit_request().dump()).body);
  EXPECT_EQ(r["aircraft_id"], Service::sample_aircraft_id);
  EXPECT_EQ(r["accuracy"], (json{{"mode", "faithful"}}));
  EXPECT_EQ(r["weight_tolerance_lb"], 1.0);
  EXPECT_EQ(r["rules"]["flap_deg"], 25.0);
  EXPECT_EQ(r["conditions"], (json{{"runway_altitude_ft", 2500.0}, {"headwind_kt", 0.0}, {"atmosphere", {{"day", "hot"}}}}));
  EXPECT_FALSE(r.contains("min_climb_rate_fpm"));
  const json& w = r["weight_limit"];
  EXPECT_EQ(w["status"], "found");
  EXPECT_EQ(w["binding_constraint"], "field_length");
  EXPECT_FALSE(w.contains("binding_status"));
  EXPECT_EQ(w["runway_length_available_ft"], 2500.0);
  EXPECT_EQ(w["balanced_field_length_ft"], r["result"]["balanced_field_length_ft"]);
  EXPECT_DOUBLE_EQ(w["margin_ft"].get<double>(), 2500.0 - w["balanced_field_length_ft"].get<double>());
  EXPECT_GT(w["next_weight_lb"].get<double>(), w["weight_lb"].get<double>());
  EXPECT_GT(w["next_balanced_field_length_ft"].get<double>(), 2500.0);
  EXPECT_GT(w["solver_runs"].get<int>(), 2);
  EXPECT_EQ(r["result"]["status"], "balanced");
  EXPECT_FALSE(r["result"].contains("history"));

  json with_history = takeoff_limit_request();
  with_history["options"] = {{"history", "conditions"}};
  with_history["min_climb_rate_fpm"] = -100000;  // never binds
  const json h = json::parse(s.takeoff_weight_limit(with_history.dump()).body);
  EXPECT_TRUE(h["result"].contains("history"));
  EXPECT_EQ(h["min_climb_rate_fpm"], -100000.0);
  EXPECT_EQ(h["weight_limit"]["weight_lb"], w["weight_lb"]);

  const json l = json::parse(s.landing_weight_limit(landing_limit_request().dump()).body);
  EXPECT_EQ(l["weight_limit"]["status"], "found");
  EXPECT_EQ(l["weight_limit"]["landing_distance_available_ft"], 1400.0);
  EXPECT_EQ(l["weight_limit"]["total_distance_ft"], l["result"]["total_distance_ft"]);
  EXPECT_TRUE(l["weight_limit"].contains("next_total_distance_ft"));
  EXPECT_EQ(l["rules"]["obstacle_height_ft"], 50.0);
}

TEST(WeightLimit, RangeEndsAndNoneFits) {
  Service s;
  json all_fit = takeoff_limit_request();
  all_fit["max_weight_lb"] = 110000;
  const json a = json::parse(s.takeoff_weight_limit(all_fit.dump()).body);
  EXPECT_EQ(a["weight_limit"]["status"], "max_weight_fits");
  EXPECT_EQ(a["weight_limit"]["binding_constraint"], "max_weight");
  EXPECT_EQ(a["weight_limit"]["weight_lb"], 110000.0);
  EXPECT_TRUE(a["weight_limit"]["next_weight_lb"].is_null());

  json none = takeoff_limit_request();
  none["runway_length_available_ft"] = 100;
  const json n = json::parse(s.takeoff_weight_limit(none.dump()).body);
  EXPECT_EQ(n["weight_limit"]["status"], "none_fits");
  EXPECT_TRUE(n["weight_limit"]["weight_lb"].is_null());
  EXPECT_TRUE(n["weight_limit"]["margin_ft"].is_null());
  EXPECT_EQ(n["weight_limit"]["next_weight_lb"], 100000.0);
  EXPECT_FALSE(n.contains("result"));
}

TEST(WeightLimit, RefusalsNameTheField) {
  Service s;
  const auto takeoff = [&](const std::function<void(json&)>& change) {
    json b = takeoff_limit_request();
    change(b);
    return problem_of([&] { s.takeoff_weight_limit(b.dump()); });
  };
  EXPECT_EQ(takeoff([](json& b) { b["conditions"]["weight_lb"] = 135000; }), "422 invalid-field /conditions/weight_lb");
  EXPECT_EQ(takeoff([](json& b) { b.erase("runway_length_available_ft"); }),
            "422 invalid-field /runway_length_available_ft");
  EXPECT_EQ(takeoff([](json& b) { b["runway_length_available_ft"] = 0; }),
            "422 invalid-field /runway_length_available_ft");
  EXPECT_EQ(takeoff([](json& b) { b.erase("min_weight_lb"); }), "422 invalid-field /min_weight_lb");
  EXPECT_EQ(takeoff([](json& b) { b["min_weight_lb"] = -1; }), "422 invalid-field /min_weight_lb");
  EXPECT_EQ(takeoff([](json& b) { b["max_weight_lb"] = 100000; }), "422 invalid-field /max_weight_lb");
  EXPECT_EQ(takeoff([](json& b) { b["max_weight_lb"] = 6e6; }), "422 invalid-field /max_weight_lb");
  EXPECT_EQ(takeoff([](json& b) { b["weight_tolerance_lb"] = 0; }), "422 invalid-field /weight_tolerance_lb");
  EXPECT_EQ(takeoff([](json& b) { b["min_climb_rate_fpm"] = "steep"; }), "422 wrong-type /min_climb_rate_fpm");
  EXPECT_EQ(takeoff([](json& b) { b.erase("rules"); }), "422 invalid-field /rules");
  EXPECT_EQ(takeoff([](json& b) { b.erase("conditions"); }), "422 invalid-field /conditions");
  EXPECT_EQ(takeoff([](json& b) { b["landing_distance_available_ft"] = 1; }),
            "422 unknown-field /landing_distance_available_ft");
  EXPECT_EQ(takeoff([](json& b) { b["accuracy"] = {{"mode", "converged"}, {"tolerance", 0.1}}; }),
            "422 invalid-field /accuracy/tolerance");
  EXPECT_EQ(takeoff([](json& b) { b["aircraft_id"] = "0123"; }), "404 unknown-aircraft /aircraft_id");
  json landing = landing_limit_request();
  landing["min_climb_rate_fpm"] = 100;
  EXPECT_EQ(problem_of([&] { s.landing_weight_limit(landing.dump()); }), "422 unknown-field /min_climb_rate_fpm");
  landing = landing_limit_request();
  landing.erase("landing_distance_available_ft");
  EXPECT_EQ(problem_of([&] { s.landing_weight_limit(landing.dump()); }),
            "422 invalid-field /landing_distance_available_ft");
  landing = landing_limit_request();
  landing["aircraft_id"] = "another";
  EXPECT_EQ(problem_of([&] { s.landing_weight_limit(landing.dump(), Service::sample_aircraft_id); }),
            "422 invalid-field /aircraft_id");
}

TEST(WeightLimit, ARepeatedAnalysisIsACacheHitAndTheAccuracyIsItsKey) {
  Service s;
  const Response first = s.takeoff_weight_limit(takeoff_limit_request().dump());
  const Response second = s.takeoff_weight_limit(takeoff_limit_request().dump(), Service::sample_aircraft_id);
  EXPECT_EQ(header(first, "X-Cache"), "miss");
  EXPECT_EQ(header(second, "X-Cache"), "hit");
  EXPECT_TRUE(first.solved_now);
  EXPECT_FALSE(second.solved_now);
  EXPECT_EQ(first.body, second.body);
  EXPECT_EQ(s.stats().result_cache.hits, 1u);
  json other = takeoff_limit_request();
  other["weight_tolerance_lb"] = 10;
  EXPECT_EQ(header(s.takeoff_weight_limit(other.dump()), "X-Cache"), "miss");
  other["accuracy"] = {{"mode", "converged"}, {"tolerance", 1e-6}};
  const Response converged = s.takeoff_weight_limit(other.dump());
  EXPECT_EQ(header(converged, "X-Cache"), "miss");
  EXPECT_EQ(json::parse(converged.body)["accuracy"], other["accuracy"]);
  EXPECT_EQ(header(s.landing_weight_limit(landing_limit_request().dump()), "X-Cache"), "miss");
}

TEST(WeightLimit, ARunCutShortByTheDeadlineIsNotCached) {
  ServiceConfig config;
  config.compute_deadline = std::chrono::milliseconds(0);
  Service s(config);
  const Response first = s.takeoff_weight_limit(takeoff_limit_request().dump());
  EXPECT_EQ(json::parse(first.body)["weight_limit"]["status"], "deadline_exceeded");
  EXPECT_EQ(header(s.takeoff_weight_limit(takeoff_limit_request().dump()), "X-Cache"), "miss");
  EXPECT_EQ(header(s.takeoff_sensitivities(sensitivities_request().dump()), "X-Cache"), "miss");
  EXPECT_EQ(header(s.takeoff_sensitivities(sensitivities_request().dump()), "X-Cache"), "miss");
  s.charts(chart_request().dump());
  EXPECT_EQ(header(s.charts(chart_request().dump()), "X-Cache-Hits"), "0");
  EXPECT_EQ(s.stats().result_cache.entries, 0u);
}

TEST(Sensitivities, DefaultsEchoedFiguresAndCache) {
  Service s;
  const Response first = s.takeoff_sensitivities(sensitivities_request().dump());
  const json r = json::parse(first.body);
  EXPECT_EQ(r["steps"], (json{{"weight_lb", 1000.0}, {"runway_altitude_ft", 500.0}, {"temperature_F", 5.0}, {"headwind_kt", 2.0}, {"runway_slope_percent", 0.5}, {"wind_speed_kt", 2.0}}));
  EXPECT_EQ(r["accuracy"], (json{{"mode", "faithful"}}));
  EXPECT_EQ(r["base"]["status"], "balanced");
  EXPECT_TRUE(r["base"]["valid"].get<bool>());
  EXPECT_NEAR(r["base"]["balanced_field_length_ft"].get<double>(), 2405.41, 0.01);
  for (const auto& [variable, value, step] :
       {std::tuple{"weight", "ft_per_1000_lb", "step_lb"}, {"runway_altitude", "ft_per_1000_ft", "step_ft"},
        {"temperature", "ft_per_deg_F", "step_deg_F"}, {"headwind", "ft_per_kt", "step_kt"}}) {
    SCOPED_TRACE(variable);
    const json& x = r["sensitivities"][variable];
    EXPECT_EQ(x.size(), 7u) << x;
    EXPECT_EQ(x[value].is_number(), x["valid"].get<bool>()) << x;  // null when not valid
    EXPECT_TRUE(x[step].is_number());
    EXPECT_TRUE(x["spans_jump"].is_boolean());
    EXPECT_TRUE(x["jump_ft"].is_number());
    EXPECT_TRUE(x["note"].is_string());
    EXPECT_TRUE(x["scheme"] == "central" || x["scheme"] == "forward" || x["scheme"] == "backward");
  }
  EXPECT_GT(r["sensitivities"]["weight"]["ft_per_1000_lb"].get<double>(), 0.0);  // heavier needs more runway
  EXPECT_LT(r["sensitivities"]["headwind"]["ft_per_kt"].get<double>(), 0.0);     // a headwind shortens it
  EXPECT_EQ(r["sensitivities"]["headwind"]["scheme"], "forward");                 // from a zero headwind
  EXPECT_GT(r["solver_runs"].get<int>(), 4);
  EXPECT_EQ(header(first, "X-Cache"), "miss");
  EXPECT_EQ(header(s.takeoff_sensitivities(sensitivities_request().dump()), "X-Cache"), "hit");
  json steps = sensitivities_request();
  steps["steps"] = {{"weight_lb", 500}};
  const json other = json::parse(s.takeoff_sensitivities(steps.dump()).body);
  EXPECT_EQ(other["sensitivities"]["weight"]["step_lb"], 500.0);
  EXPECT_EQ(other["steps"]["runway_altitude_ft"], 500.0);

  json landing = {{"aircraft_id", Service::sample_aircraft_id}, {"conditions", sample_conditions()},
                  {"rules", landing_rules()}};
  const json l = json::parse(s.landing_sensitivities(landing.dump()).body);
  EXPECT_EQ(l["base"]["status"], "ok");
  EXPECT_TRUE(l["base"]["total_distance_ft"].is_number());
  EXPECT_EQ(l["rules"]["obstacle_height_ft"], 50.0);
  landing.erase("rules");  // every landing rule has a default
  const json defaults = json::parse(s.landing_sensitivities(landing.dump()).body);
  EXPECT_EQ(defaults["rules"]["flap_deg"], 60.0);
  EXPECT_EQ(defaults["base"]["status"], "nosewheel_first");
  EXPECT_FALSE(defaults["base"]["valid"].get<bool>());
  EXPECT_TRUE(defaults["base"]["total_distance_ft"].is_null());

  steps["steps"] = {{"altitude_ft", 100}};
  EXPECT_EQ(problem_of([&] { s.takeoff_sensitivities(steps.dump()); }), "422 unknown-field /steps/altitude_ft");
  steps["steps"] = {{"weight_lb", 0}};
  EXPECT_EQ(problem_of([&] { s.takeoff_sensitivities(steps.dump()); }), "422 invalid-field /steps/weight_lb");
  steps = sensitivities_request();
  steps["conditions"].erase("weight_lb");
  EXPECT_EQ(problem_of([&] { s.takeoff_sensitivities(steps.dump()); }), "422 invalid-field /conditions/weight_lb");
  steps = sensitivities_request();
  steps["options"] = {{"history", "all"}};
  EXPECT_EQ(problem_of([&] { s.takeoff_sensitivities(steps.dump()); }), "422 unknown-field /options");
}

TEST(Sensitivities, AStepOutOfTheRangeIsAnInvalidFigureNotAnError) {
  Service s;
  json r = sensitivities_request();
  r["steps"] = {{"weight_lb", 4.9e6}};
  const json x = json::parse(s.takeoff_sensitivities(r.dump()).body)["sensitivities"]["weight"];
  EXPECT_FALSE(x["valid"].get<bool>());
  EXPECT_TRUE(x["ft_per_1000_lb"].is_null());
  EXPECT_FALSE(x["note"].get<std::string>().empty());
}

TEST(Charts, CurvesPointsAndLimitsAsAsked) {
  Service s;
  const Response first = s.charts(chart_request().dump());
  const json r = json::parse(first.body);
  EXPECT_EQ(r["accuracy"], (json{{"mode", "faithful"}}));
  EXPECT_EQ(r["headwind_kt"], 0.0);
  EXPECT_EQ(r["takeoff_rules"]["flap_deg"], 25.0);
  EXPECT_EQ(r["landing_rules"]["flap_deg"], 50.0);
  ASSERT_EQ(r["curves"].size(), 4u);
  // Altitude outer, atmosphere inner.
  EXPECT_EQ(r["curves"][1]["runway_altitude_ft"], 0.0);
  EXPECT_EQ(r["curves"][1]["atmosphere"]["day"], "hot");
  EXPECT_EQ(r["curves"][2]["runway_altitude_ft"], 2500.0);
  for (const json& c : r["curves"]) {
    ASSERT_EQ(c["points"].size(), 2u);
    EXPECT_EQ(c["points"][1]["weight_lb"], 135000.0);
    EXPECT_EQ(c["points"][0]["takeoff"].size(), 7u);
    EXPECT_EQ(c["points"][0]["landing"].size(), 5u);
    EXPECT_EQ(c["takeoff_weight_limit"]["status"], "found");
    EXPECT_EQ(c["landing_weight_limit"]["landing_distance_available_ft"], 1400.0);
  }
  EXPECT_EQ(header(first, "X-Cache-Hits"), "0");
  EXPECT_EQ(header(s.charts(chart_request().dump()), "X-Cache-Hits"), "4");

  json takeoff_only = chart_request();
  takeoff_only.erase("landing_rules");
  takeoff_only.erase("landing_distance_available_ft");
  takeoff_only.erase("runway_length_available_ft");
  takeoff_only.erase("min_weight_lb");
  takeoff_only.erase("max_weight_lb");
  const json t = json::parse(s.charts(takeoff_only.dump()).body);
  EXPECT_FALSE(t["curves"][0]["points"][0].contains("landing"));
  EXPECT_FALSE(t["curves"][0].contains("takeoff_weight_limit"));
  EXPECT_FALSE(t.contains("landing_rules"));
  EXPECT_EQ(t["curves"][3]["points"][1]["takeoff"], r["curves"][3]["points"][1]["takeoff"]);
}

TEST(Charts, TheSameWithOneThreadOrTwo) {
  ServiceConfig one;
  one.matrix_threads = 1;
  ServiceConfig two;
  two.matrix_threads = 2;
  EXPECT_EQ(Service(one).charts(chart_request().dump()).body, Service(two).charts(chart_request().dump()).body);
}

TEST(Charts, Csv) {
  Service s;
  const Response points = s.charts(chart_request().dump(), {}, ChartFormat::csv_points);
  EXPECT_EQ(points.content_type, "text/csv; charset=utf-8; header=present");
  EXPECT_EQ(header(points, "Content-Disposition"), "attachment; filename=\"milstol-chart.csv\"");
  EXPECT_EQ(points.body.rfind("runway_altitude_ft,day,temperature_F,weight_lb,takeoff_status,balanced_field_length_ft,"
                              "v1_kt,vr_kt,vlof_kt,landing_status,total_landing_distance_ft,approach_speed_kt\r\n",
                              0),
            0u);
  size_t rows = 0;
  for (size_t at = points.body.find("\r\n"); at != std::string::npos; at = points.body.find("\r\n", at + 2)) ++rows;
  EXPECT_EQ(rows, 1u + 4u * 2u);
  const json curves = json::parse(s.charts(chart_request().dump()).body)["curves"];
  EXPECT_NE(points.body.find("2500.0,hot,,135000.0,balanced," +
                             curves[3]["points"][1]["takeoff"]["balanced_field_length_ft"].dump() + ","),
            std::string::npos)
      << points.body;
  const Response limits = s.charts(chart_request().dump(), {}, ChartFormat::csv_weight_limits);
  EXPECT_EQ(limits.body.rfind("runway_altitude_ft,day,temperature_F,takeoff_limit_status,takeoff_weight_lb,"
                              "takeoff_binding_constraint,landing_limit_status,landing_weight_lb,"
                              "landing_binding_constraint\r\n0.0,standard,,found," +
                                  curves[0]["takeoff_weight_limit"]["weight_lb"].dump() + ",field_length,found,",
                              0),
            0u)
      << limits.body;
}

TEST(Charts, RefusalsAndTheCaseBudget) {
  ServiceConfig config;
  config.max_grid_cases = 130;
  Service s(config);
  const auto charts = [&](const std::function<void(json&)>& change, ChartFormat format = ChartFormat::json) {
    json b = chart_request();
    change(b);
    return problem_of([&] { s.charts(b.dump(), {}, format); });
  };
  // 2 weights x 2 altitudes x 2 atmospheres = 8 cases, and 4 curves x 2 limits x 30.
  EXPECT_EQ(charts([](json&) {}), "422 grid-too-large /weights_lb");
  EXPECT_EQ(charts([](json& b) { b.erase("landing_distance_available_ft"); }), "no problem");  // 8 + 120
  EXPECT_EQ(charts([](json& b) { b.erase("landing_rules"); }), "422 invalid-field /landing_distance_available_ft");
  EXPECT_EQ(charts([](json& b) { b.erase("takeoff_rules"); }), "422 invalid-field /runway_length_available_ft");
  EXPECT_EQ(charts([](json& b) {
              b.erase("landing_distance_available_ft");
              b.erase("min_weight_lb");
            }),
            "422 invalid-field /min_weight_lb");
  EXPECT_EQ(charts([](json& b) {
              b.erase("landing_distance_available_ft");
              b["max_weight_lb"] = 90000;
            }),
            "422 invalid-field /max_weight_lb");
  EXPECT_EQ(charts([](json& b) {
              b.erase("landing_distance_available_ft");
              b["runway_length_available_ft"] = -1;
            }),
            "422 invalid-field /runway_length_available_ft");
  const auto no_limits = [](json& b) {
    b.erase("landing_distance_available_ft");
    b.erase("runway_length_available_ft");
  };
  EXPECT_EQ(charts(no_limits), "422 invalid-field /min_weight_lb");
  EXPECT_EQ(charts([&](json& b) {
              no_limits(b);
              b.erase("min_weight_lb");
              b.erase("max_weight_lb");
            },
                   ChartFormat::csv_weight_limits),
            "422 invalid-field /runway_length_available_ft");
  EXPECT_EQ(charts([](json& b) {
              b.erase("takeoff_rules");
              b.erase("landing_rules");
            }),
            "422 invalid-field /takeoff_rules");
  // The values are checked after the budget.
  EXPECT_EQ(charts([](json& b) {
              b.erase("landing_distance_available_ft");
              b["headwind_kt"] = 500;
            }),
            "422 invalid-field /headwind_kt");
  EXPECT_EQ(charts([](json& b) {
              b.erase("landing_distance_available_ft");
              b["runway_altitudes_ft"] = {0, 50000};
            }),
            "422 invalid-field /runway_altitudes_ft/1");
  EXPECT_EQ(charts([](json& b) { b["headwinds_kt"] = {0}; }), "422 unknown-field /headwinds_kt");
  EXPECT_EQ(charts([](json& b) { b["weights_lb"] = json::array(); }), "422 invalid-field /weights_lb");
  EXPECT_EQ(charts([](json& b) { b["atmospheres"] = {{{"day", "warm"}}}; }), "422 invalid-field /atmospheres/0/day");
}

}  // namespace
