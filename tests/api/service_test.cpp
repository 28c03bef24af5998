// The service without HTTP: stores, caches and the LRU bound.
#include "milstol/api/service.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;
using namespace milstol::api;
using nlohmann::json;

namespace {

json takeoff_request(double weight_lb) {
  return {{"aircraft_id", Service::sample_aircraft_id},
          {"conditions", {{"weight_lb", weight_lb}, {"runway_altitude_ft", 2500}, {"atmosphere", {{"day", "hot"}}}}},
          {"rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}}};
}

TEST(Service, StoresOnceAndFindsById) {
  Service s;
  json definition = to_json(reference::sample_aircraft());
  definition["name"] = "a client's copy";
  const std::string body = definition.dump();
  const Response first = s.post_aircraft(body);
  const Response second = s.post_aircraft(body);
  EXPECT_EQ(first.status, 201);
  EXPECT_EQ(second.status, 200);
  const std::string id = json::parse(first.body)["id"];
  EXPECT_EQ(s.get_aircraft(id, "").status, 200);
  EXPECT_EQ(s.get_aircraft(id, "\"" + id + "\"").status, 304);
}

TEST(Service, TheBuiltInSampleIsFoundByItsContentHashToo) {
  Service s;
  const Response r = s.post_aircraft(to_json(reference::sample_aircraft()).dump());
  EXPECT_EQ(r.status, 200);  // already known
  const std::string id = json::parse(r.body)["id"];
  EXPECT_EQ(id.size(), 32u);
  EXPECT_EQ(s.get_aircraft(id, "").body, s.get_aircraft(Service::sample_aircraft_id, "").body);
  const json list = json::parse(s.list_aircraft().body);
  ASSERT_EQ(list["builtin"].size(), 1u);
  EXPECT_EQ(list["builtin"][0]["content_id"], id);
}

TEST(Service, IfNoneMatchTakesListsAndWeakTags) {
  Service s;
  const std::string id = Service::sample_aircraft_id;
  EXPECT_EQ(s.get_aircraft(id, "W/\"" + id + "\"").status, 304);
  EXPECT_EQ(s.get_aircraft(id, "\"other\", \"" + id + "\"").status, 304);
  EXPECT_EQ(s.get_aircraft(id, "*").status, 304);
  EXPECT_EQ(s.get_aircraft(id, "\"other\"").status, 200);
}

TEST(Service, ResultCacheHitsAndTheLruBound) {
  ServiceConfig config;
  config.result_cache_bytes = 6000;  // room for about two results
  Service s(config);
  s.takeoff(takeoff_request(130000).dump());
  const Response again = s.takeoff(takeoff_request(130000).dump());
  EXPECT_EQ(again.headers.back().second, "hit");
  s.takeoff(takeoff_request(131000).dump());
  s.takeoff(takeoff_request(132000).dump());
  s.takeoff(takeoff_request(133000).dump());
  const ServiceStats stats = s.stats();
  EXPECT_LE(stats.result_cache.bytes, 6000u);
  EXPECT_GT(stats.result_cache.evictions, 0u);
  EXPECT_EQ(stats.result_cache.hits, 1u);
  EXPECT_EQ(s.takeoff(takeoff_request(130000).dump()).headers.back().second, "miss");  // evicted
}

TEST(Service, AStoreTooSmallForTheDefinitionSaysSo) {
  ServiceConfig config;
  config.aircraft_cache_bytes = 1;  // nothing fits
  Service s(config);
  json definition = to_json(reference::sample_aircraft());
  definition["name"] = "a client's copy";
  try {
    s.post_aircraft(definition.dump());
    FAIL();
  } catch (const Problem& p) {
    EXPECT_EQ(p.status, 507);
    EXPECT_NE(p.detail.find("send it inline"), std::string::npos);
  }
  // Inline, the same definition still works.
  json request = {{"aircraft", definition}, {"conditions", {{"weight_lb", 130000}}}, {"rules", json::object()}};
  EXPECT_EQ(s.landing(request.dump()).status, 200);
}

TEST(Service, EvictedAircraftIsA404ThatSaysWhatToDo) {
  ServiceConfig config;
  config.aircraft_cache_bytes = 40000;  // about three definitions
  Service s(config);
  json definition = to_json(reference::sample_aircraft());
  definition["name"] = "a client's copy";
  const Response stored = s.post_aircraft(definition.dump());
  const std::string id = json::parse(stored.body)["id"];
  for (int i = 0; i < 4; ++i) {  // push it out
    json other = definition;
    other["name"] = "another " + std::to_string(i);
    s.post_aircraft(other.dump());
  }
  try {
    s.get_aircraft(id, "");
    FAIL();
  } catch (const Problem& p) {
    EXPECT_EQ(p.status, 404);
    EXPECT_NE(p.detail.find("POST its definition"), std::string::npos);
  }
  // The built-in sample is never evicted.
  EXPECT_EQ(s.get_aircraft(Service::sample_aircraft_id, "").status, 200);
}

// The grid's one home (the core has no grid call): weight fastest, then
// runway altitude (the 1973 executive's order), then headwind, then
// atmosphere; every case is the single run of its conditions.
TEST(Service, MatrixRunsWeightFastestThenAltitudeHeadwindAtmosphere) {
  Service s;
  const std::vector<double> weights_lb{125000, 135000}, altitudes_ft{0, 2500}, headwinds_kt{0, 10};
  const std::vector<std::string> days{"hot", "standard"};
  const json request = {{"aircraft_id", Service::sample_aircraft_id},
                        {"weights_lb", weights_lb},
                        {"runway_altitudes_ft", altitudes_ft},
                        {"headwinds_kt", headwinds_kt},
                        {"atmospheres", {{{"day", days[0]}}, {{"day", days[1]}}}},
                        {"takeoff_rules", to_json(reference::sample_takeoff_rules())},
                        {"landing_rules", to_json(reference::sample_landing_rules())}};
  const Response first = s.matrix(request.dump());
  const json answer = json::parse(first.body);
  ASSERT_EQ(answer["count"], 16);
  const json& cases = answer["cases"];
  ASSERT_EQ(cases.size(), 16u);
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(cases[i]["weight_lb"], weights_lb[i % 2]);
    EXPECT_EQ(cases[i]["runway_altitude_ft"], altitudes_ft[i / 2 % 2]);
    EXPECT_EQ(cases[i]["headwind_kt"], headwinds_kt[i / 4 % 2]);
    EXPECT_EQ(cases[i]["atmosphere"]["day"], days[i / 8]);
    EXPECT_TRUE(cases[i].contains("takeoff") && cases[i].contains("landing"));
  }
  // Case 3 is the report's sample case: the core's own run, and the single route's result.
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const TakeoffResult takeoff =
      solve_takeoff(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules());
  EXPECT_EQ(cases[3]["takeoff"]["balanced_field_length_ft"], takeoff.balanced_field_length_ft);
  const json single{{"aircraft_id", Service::sample_aircraft_id},
                    {"conditions", to_json(reference::sample_conditions())},
                    {"rules", to_json(reference::sample_takeoff_rules())}};
  EXPECT_EQ(cases[3]["takeoff"], json::parse(s.takeoff(single.dump()).body)["result"]);
  // Asked again, every case's two results come from the cache.
  const Response again = s.matrix(request.dump());
  EXPECT_EQ(again.body, first.body);
  EXPECT_EQ(again.headers.back(), std::make_pair(std::string("X-Cache-Hits"), std::string("32")));
}

TEST(Service, MatrixIsTheSameWithOneThreadOrTwo) {
  ServiceConfig one;
  one.matrix_threads = 1;
  ServiceConfig two;
  two.matrix_threads = 2;
  const json request = {{"aircraft_id", Service::sample_aircraft_id},
                        {"weights_lb", {120000, 130000, 140000}},
                        {"runway_altitudes_ft", {0, 3000}},
                        {"takeoff_rules", {{"vmcg_kt", 65}, {"vmca_kt", 85}}},
                        {"landing_rules", json::object()}};
  EXPECT_EQ(Service(one).matrix(request.dump()).body, Service(two).matrix(request.dump()).body);
}

}  // namespace
