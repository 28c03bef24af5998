#include "grid_cases.hpp"

#include <atomic>
#include <memory>
#include <vector>

#include "case_results.hpp"
#include "milstol/api/text.hpp"
#include "parallel_for.hpp"
#include "spliced_json.hpp"

namespace milstol::api {

std::string solve_grid(ServiceState& state, const StoredAircraft& a, const Grid& g, const AccuracyOptions& accuracy,
                       std::chrono::steady_clock::time_point deadline, unsigned threads, size_t* hits) {
  struct Case {
    Conditions conditions;
    std::shared_ptr<const std::string> takeoff, landing;
  };
  std::vector<Case> cases;
  cases.reserve(g.size());
  for (const AtmosphereSpec& atm : g.atmospheres)
    for (double wind : g.headwinds_kt)
      for (double h : g.altitudes_ft)
        for (double w : g.weights_lb) cases.push_back({Conditions{w, h, wind, atm}, nullptr, nullptr});
  const std::string takeoff_rules = g.takeoff ? dump_text(to_json(*g.takeoff)) : "";
  const std::string landing_rules = g.landing ? dump_text(to_json(*g.landing)) : "";
  std::atomic<size_t> hit_count{0};
  const HistoryOptions no_history;
  const RunContext q{a, no_history, deadline, accuracy};
  parallel_for(cases.size(), threads, [&](size_t i) {
    bool hit = false;
    if (g.takeoff) {
      cases[i].takeoff = case_result(state, q, cases[i].conditions, *g.takeoff, takeoff_rules, &hit);
      hit_count += hit;
    }
    if (g.landing) {
      cases[i].landing = case_result(state, q, cases[i].conditions, *g.landing, landing_rules, &hit);
      hit_count += hit;
    }
  });
  *hits += hit_count;
  std::string out = "[";
  for (const Case& c : cases) {
    if (out.size() > 1) out += ',';
    SplicedObject item(to_json(c.conditions));
    if (c.takeoff) item.add("takeoff", *c.takeoff);
    if (c.landing) item.add("landing", *c.landing);
    out += item.finish();
  }
  return out + "]";
}

}  // namespace milstol::api
