// The route table against openapi.yaml, both ways, and what it answers for
// paths and methods it does not route.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "route_table.hpp"

using namespace milstol::server;

namespace {

// "GET /v1/aircraft/{id}" for every operation of openapi.yaml: its paths are
// the lines indented two spaces under "paths:", its operations the lines
// indented four spaces that name an HTTP method.
std::set<std::string> documented_operations() {
  std::ifstream in(MILSTOL_OPENAPI);
  std::set<std::string> out;
  std::string line, path;
  bool in_paths = false;
  const std::regex path_line(R"(^  (/[^:]*):\s*$)");
  const std::regex method_line(R"(^    (get|put|post|delete|options|head|patch|trace):\s*$)");
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') in_paths = line.rfind("paths:", 0) == 0;
    if (!in_paths) continue;
    std::smatch m;
    if (std::regex_match(line, m, path_line)) path = m[1];
    else if (std::regex_match(line, m, method_line)) {
      std::string method = m[1];
      for (char& c : method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      out.insert(method + " " + path);
    }
  }
  return out;
}

std::set<std::string> routed_operations() {
  std::set<std::string> out;
  for (const RouteEntry& e : expanded_routes()) out.insert(e.method + " " + e.path);
  return out;
}

TEST(RouteTable, EveryRouteIsDocumentedAndEveryDocumentedOperationIsRouted) {
  const std::set<std::string> documented = documented_operations();
  const std::set<std::string> routed = routed_operations();
  ASSERT_GT(documented.size(), 20u) << "openapi.yaml was not read";
  for (const std::string& op : routed) EXPECT_TRUE(documented.count(op)) << op << " is routed but not in openapi.yaml";
  for (const std::string& op : documented) EXPECT_TRUE(routed.count(op)) << op << " is in openapi.yaml but not routed";
}

TEST(RouteTable, EachOperationIsRoutedOnce) {
  std::set<std::string> seen;
  for (const RouteEntry& e : expanded_routes()) EXPECT_TRUE(seen.insert(e.method + " " + e.path).second) << e.path;
}

TEST(RouteTable, PathsMatchTheirTemplateAndSayWhatIsAllowed) {
  EXPECT_EQ(match_path("/v1/takeoff").allow, "POST");
  EXPECT_EQ(match_path("/v1/aircraft").allow, "GET, HEAD, POST");
  EXPECT_EQ(match_path("/v1/aircraft/abc").path_template, "/v1/aircraft/{id}");
  EXPECT_EQ(match_path("/v1/aircraft/abc/takeoff/weight-limit").path_template,
            "/v1/aircraft/{id}/takeoff/weight-limit");
  EXPECT_EQ(match_path("/openapi.yaml").path_template, "/openapi.yaml");  // the literal wins over /{asset}
  EXPECT_EQ(match_path("/app.js").path_template, "/{asset}");
  EXPECT_EQ(match_path("/healthz").allow, "GET, HEAD");
  EXPECT_TRUE(match_path("/v1/aircraft/a/b/c").path_template.empty());
  EXPECT_TRUE(match_path("/v1/nothing").path_template.empty());
}

TEST(RouteTable, AMatchNamesTheSegmentOfItsIdAndTheRouteOfEachMethod) {
  const PathMatch m = match_path("/v1/aircraft/abc123/charts");
  EXPECT_EQ(m.id, "abc123");
  ASSERT_NE(m.post, nullptr);
  EXPECT_EQ(m.post->path, "/v1/aircraft/{id}/charts");
  EXPECT_TRUE(m.post->by_id);
  EXPECT_EQ(m.get, nullptr);
  const PathMatch both = match_path("/v1/aircraft");
  ASSERT_NE(both.get, nullptr);
  ASSERT_NE(both.post, nullptr);
  EXPECT_TRUE(match_path("/v1/aircraft/").path_template.empty());  // an empty segment is no id
  EXPECT_TRUE(match_path("").path_template.empty());
}

}  // namespace
