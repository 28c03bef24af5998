// The service without HTTP: stores, caches and the LRU bound.
#include "milstol/api/service.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "milstol/api/wire.hpp"
#include "milstol/reference_case.hpp"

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
