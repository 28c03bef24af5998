#include "grid_cases.hpp"

#include <atomic>

#include "case_results.hpp"
#include "conditions_text.hpp"
#include "milstol/api/text.hpp"
#include "parallel_for.hpp"
#include "spliced_json.hpp"

namespace milstol::api {

std::vector<GridCase> solve_grid_cases(ServiceState& state, const StoredAircraft& a, const Grid& g,
                                       const AccuracyOptions& accuracy,
                                       std::chrono::steady_clock::time_point deadline, unsigned threads,
                                       size_t* hits) {
  std::vector<GridCase> cases;
  cases.reserve(g.size());
  for (const AtmosphereSpec& atm : g.atmospheres)
    for (double wind : g.headwinds_kt)
      for (double h : g.altitudes_ft)
        for (double w : g.weights_lb) cases.push_back({g.at(w, h, wind, atm), {}, nullptr, nullptr});
  const std::string takeoff_rules = g.takeoff ? dump_text(to_json(*g.takeoff)) : "";
  const std::string landing_rules = g.landing ? dump_text(to_json(*g.landing)) : "";
  std::atomic<size_t> hit_count{0};
  const HistoryOptions no_history;
  const RunContext q{a, no_history, deadline, accuracy};
  parallel_for(cases.size(), threads, [&](size_t i) {
    GridCase& c = cases[i];
    c.conditions_json = conditions_text(c.conditions);
    bool hit = false;
    if (g.takeoff) {
      c.takeoff = case_result(state, q, c.conditions, c.conditions_json, *g.takeoff, takeoff_rules, &hit);
      hit_count += hit;
    }
    if (g.landing) {
      c.landing = case_result(state, q, c.conditions, c.conditions_json, *g.landing, landing_rules, &hit);
      hit_count += hit;
    }
  });
  *hits += hit_count;
  return cases;
}

std::string solve_grid(ServiceState& state, const StoredAircraft& a, const Grid& g, const AccuracyOptions& accuracy,
                       std::chrono::steady_clock::time_point deadline, unsigned threads, size_t* hits) {
  std::string out = "[";
  for (const GridCase& c : solve_grid_cases(state, a, g, accuracy, deadline, threads, hits)) {
    if (out.size() > 1) out += ',';
    SplicedObject item = SplicedObject::of_text(c.conditions_json);
    if (c.takeoff) item.add("takeoff", *c.takeoff);
    if (c.landing) item.add("landing", *c.landing);
    out += item.finish();
  }
  return out + "]";
}

}  // namespace milstol::api
