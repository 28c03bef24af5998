// The planner analyses on the sample aircraft: every figure is checked
// against the solver itself (fed back, or differenced by hand).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "random_cases.hpp"

using namespace milstol;
using fixtures::balanced;
using fixtures::Draw;
using fixtures::random_conditions;

namespace {

class AnalysesFixture : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules takeoff_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();
  // The liftoff speed set by the stall: the field grows with altitude and heat.
  TakeoffRules stall_rules = fixtures::stall_set_liftoff_rules();

  static WeightLimitQuery query(double altitude_ft, DayType day, double available_ft) {
    WeightLimitQuery q;
    q.conditions.runway_altitude_ft = altitude_ft;
    q.conditions.atmosphere.day = day;
    q.distance_available_ft = available_ft;
    q.min_weight_lb = 100000;
    q.max_weight_lb = 160000;
    return q;
  }
  Conditions at(const WeightLimitQuery& q, double weight_lb) const {
    Conditions c = q.conditions;
    c.weight_lb = weight_lb;
    return c;
  }
};

using AnalysesWeightLimit = AnalysesFixture;
using AnalysesSensitivities = AnalysesFixture;
using AnalysesChart = AnalysesFixture;

struct Runway {
  double altitude_ft;
  DayType day;
  double available_ft;
};

// Lengths chosen (by running) so that most land on a continuous stretch of
// the field length, where the 1 ft criterion is what stops the search, and
// two fall in the 50-60 ft jump of a 1% liftoff speed raise.
TEST_F(AnalysesWeightLimit, TakeoffWeightFedBackFillsTheRunway) {
  const Runway runways[] = {
      {0, DayType::standard, 2200}, {0, DayType::standard, 2500}, {0, DayType::standard, 2800},
      {0, DayType::standard, 3200}, {0, DayType::standard, 2600}, {4000, DayType::hot, 2500},
      {4000, DayType::hot, 2900},   {4000, DayType::hot, 3000},
  };
  int jumps = 0;
  for (const Runway& r : runways) {
    SCOPED_TRACE(::testing::Message() << r.altitude_ft << " ft, " << r.available_ft << " ft available");
    const WeightLimitQuery q = query(r.altitude_ft, r.day, r.available_ft);
    const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, q, takeoff_rules);
    ASSERT_EQ(limit.status, WeightLimitStatus::found);
    EXPECT_EQ(limit.binding, BindingConstraint::field_length);
    EXPECT_LE(limit.solver_runs, 30);
    const TakeoffResult fed_back = solve_takeoff(*aircraft, at(q, limit.weight_lb), takeoff_rules);
    ASSERT_TRUE(balanced(fed_back));
    ASSERT_TRUE(limit.result);
    EXPECT_EQ(fed_back.balanced_field_length_ft, limit.result->balanced_field_length_ft);
    EXPECT_LE(fed_back.balanced_field_length_ft, r.available_ft);
    const TakeoffResult next = solve_takeoff(*aircraft, at(q, limit.next_weight_lb), takeoff_rules);
    EXPECT_GT(next.balanced_field_length_ft, r.available_ft);
    EXPECT_EQ(next.balanced_field_length_ft, limit.next_distance_ft);
    EXPECT_GT(limit.next_weight_lb, limit.weight_lb);
    if (limit.distance_jumps) {
      ++jumps;
      EXPECT_LE(limit.next_weight_lb - limit.weight_lb, q.weight_tolerance_lb);
      EXPECT_GT(next.balanced_field_length_ft - fed_back.balanced_field_length_ft, jump_threshold_ft);
    } else {
      EXPECT_LE(r.available_ft - fed_back.balanced_field_length_ft, 1.0);
    }
  }
  EXPECT_GE(jumps, 1);
  EXPECT_LE(jumps, 2);
}

TEST_F(AnalysesWeightLimit, LandingWeightFedBackFillsTheDistance) {
  const Runway runways[] = {
      {0, DayType::standard, 1200}, {0, DayType::standard, 1300}, {0, DayType::standard, 1400},
      {4000, DayType::hot, 1100},   {4000, DayType::hot, 1400},   {0, DayType::standard, 1100},
  };
  int jumps = 0;
  for (const Runway& r : runways) {
    SCOPED_TRACE(::testing::Message() << r.altitude_ft << " ft, " << r.available_ft << " ft available");
    const WeightLimitQuery q = query(r.altitude_ft, r.day, r.available_ft);
    const LandingWeightLimit limit = landing_weight_limit(*aircraft, q, landing_rules);
    ASSERT_EQ(limit.status, WeightLimitStatus::found);
    EXPECT_EQ(limit.binding, BindingConstraint::field_length);
    EXPECT_LE(limit.solver_runs, 30);
    const LandingResult fed_back = solve_landing(*aircraft, at(q, limit.weight_lb), landing_rules);
    ASSERT_EQ(fed_back.status, LandingStatus::ok);
    EXPECT_LE(fed_back.total_distance_ft, r.available_ft);
    const LandingResult next = solve_landing(*aircraft, at(q, limit.next_weight_lb), landing_rules);
    EXPECT_GT(next.total_distance_ft, r.available_ft);
    if (limit.distance_jumps) {
      ++jumps;
      EXPECT_GT(next.total_distance_ft - fed_back.total_distance_ft, jump_threshold_ft);
    } else {
      EXPECT_LE(r.available_ft - fed_back.total_distance_ft, 1.0);
    }
  }
  EXPECT_EQ(jumps, 1);  // 1,100 ft at sea level: a 1% raise of the approach speed
}

TEST_F(AnalysesWeightLimit, TheReportedRunCarriesHistoryWhenAsked) {
  const WeightLimitQuery q = query(0, DayType::standard, 2500);
  SolveOptions with_history;
  with_history.record_history = true;
  const TakeoffWeightLimit plain = takeoff_weight_limit(*aircraft, q, takeoff_rules);
  const TakeoffWeightLimit full = takeoff_weight_limit(*aircraft, q, takeoff_rules, with_history);
  ASSERT_TRUE(plain.result && full.result);
  EXPECT_TRUE(plain.result->history.empty());
  EXPECT_FALSE(full.result->history.empty());
  EXPECT_EQ(full.weight_lb, plain.weight_lb);
  EXPECT_EQ(full.result->balanced_field_length_ft, plain.result->balanced_field_length_ft);
  EXPECT_EQ(full.solver_runs, plain.solver_runs + 1);  // the reported weight, run again with history
}

TEST_F(AnalysesWeightLimit, NoneFitsWhenEvenTheLightestOverrunsTheRunway) {
  const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, query(0, DayType::standard, 1000), takeoff_rules);
  EXPECT_EQ(limit.status, WeightLimitStatus::none_fits);
  EXPECT_EQ(limit.binding, BindingConstraint::field_length);
  EXPECT_EQ(limit.binding_status, "balanced");
  EXPECT_EQ(limit.weight_lb, 0);
  EXPECT_FALSE(limit.result);
  EXPECT_EQ(limit.next_weight_lb, 100000);
  EXPECT_GT(limit.next_distance_ft, 1000);
  EXPECT_EQ(limit.solver_runs, 1);
}

TEST_F(AnalysesWeightLimit, MaxWeightFitsALongRunway) {
  SolveOptions with_history;
  with_history.record_history = true;
  const TakeoffWeightLimit limit =
      takeoff_weight_limit(*aircraft, query(0, DayType::standard, 4000), takeoff_rules, with_history);
  EXPECT_EQ(limit.status, WeightLimitStatus::max_weight_fits);
  EXPECT_EQ(limit.binding, BindingConstraint::max_weight);
  EXPECT_EQ(limit.weight_lb, 160000);
  ASSERT_TRUE(limit.result);
  EXPECT_LE(limit.result->balanced_field_length_ft, 4000);
  EXPECT_FALSE(limit.result->history.empty());
  const LandingWeightLimit landing =
      landing_weight_limit(*aircraft, query(0, DayType::standard, 1500), landing_rules);
  EXPECT_EQ(landing.status, WeightLimitStatus::max_weight_fits);
  ASSERT_TRUE(landing.result);
  EXPECT_TRUE(landing.result->history.empty());
}

TEST_F(AnalysesWeightLimit, ClimbRateBindsBeforeTheField) {
  WeightLimitQuery q = query(0, DayType::standard, 3200);  // the field alone allows about 156,000 lb
  q.min_climb_rate_fpm = 0.0;
  const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, q, takeoff_rules);
  ASSERT_EQ(limit.status, WeightLimitStatus::found);
  EXPECT_EQ(limit.binding, BindingConstraint::climb_rate);
  ASSERT_TRUE(limit.result);
  EXPECT_GE(limit.result->climb_rate_at_liftoff_fpm, 0.0);
  EXPECT_LT(limit.result->balanced_field_length_ft, 3200 - 500);
  EXPECT_LE(limit.next_weight_lb - limit.weight_lb, q.weight_tolerance_lb);
  const TakeoffResult next = solve_takeoff(*aircraft, at(q, limit.next_weight_lb), takeoff_rules);
  EXPECT_LT(next.climb_rate_at_liftoff_fpm, 0.0);
}

TEST_F(AnalysesWeightLimit, SolverStatusBindsWhenHeavierRunsHaveNoSolution) {
  WeightLimitQuery q = query(0, DayType::standard, 20000);
  q.max_weight_lb = 400000;
  const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, q, takeoff_rules);
  ASSERT_EQ(limit.status, WeightLimitStatus::found);
  EXPECT_EQ(limit.binding, BindingConstraint::solver_status);
  EXPECT_FALSE(limit.binding_status.empty());
  EXPECT_NE(limit.binding_status, "balanced");
  EXPECT_LE(limit.next_weight_lb - limit.weight_lb, q.weight_tolerance_lb);
  EXPECT_FALSE(balanced(solve_takeoff(*aircraft, at(q, limit.next_weight_lb), takeoff_rules)));
  EXPECT_TRUE(balanced(solve_takeoff(*aircraft, at(q, limit.weight_lb), takeoff_rules)));
}

TEST_F(AnalysesWeightLimit, DeadlineEndsTheSearch) {
  SolveOptions late;
  late.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  const TakeoffWeightLimit limit =
      takeoff_weight_limit(*aircraft, query(0, DayType::standard, 2500), takeoff_rules, late);
  EXPECT_EQ(limit.status, WeightLimitStatus::deadline_exceeded);
  EXPECT_EQ(limit.solver_runs, 1);
}

TEST_F(AnalysesWeightLimit, InvalidQueriesNameTheField) {
  auto field_of = [&](auto change) {
    WeightLimitQuery q = query(0, DayType::standard, 2500);
    change(q);
    try {
      takeoff_weight_limit(*aircraft, q, takeoff_rules);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return std::string("(none)");
  };
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.distance_available_ft = 0; }), "distance_available_ft");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.distance_available_ft = NAN; }), "distance_available_ft");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.distance_available_ft = INFINITY; }), "distance_available_ft");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.min_weight_lb = -1; }), "min_weight_lb");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.max_weight_lb = q.min_weight_lb; }), "max_weight_lb");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.max_weight_lb = 6e6; }), "max_weight_lb");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.weight_tolerance_lb = 0; }), "weight_tolerance_lb");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.conditions.runway_altitude_ft = -6000; }), "runway_altitude_ft");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.conditions.headwind_kt = 500; }), "headwind_kt");
  EXPECT_EQ(field_of([](WeightLimitQuery& q) { q.min_climb_rate_fpm = NAN; }), "min_climb_rate_fpm");
  WeightLimitQuery q = query(0, DayType::standard, 1300);
  q.min_weight_lb = 0;
  EXPECT_THROW(landing_weight_limit(*aircraft, q, landing_rules), InvalidInput);
}

// By value: several tests look up a sensitivity of a temporary report.
Sensitivity find(const SensitivityReport& report, const std::string& variable) {
  for (const Sensitivity& s : report.sensitivities)
    if (s.variable == variable) return s;
  throw std::logic_error("no sensitivity " + variable);
}

TEST_F(AnalysesSensitivities, ReportsTheFourVariablesInOrderWithUnits) {
  const SensitivityReport r = takeoff_sensitivities(*aircraft, reference::sample_conditions(), takeoff_rules);
  ASSERT_EQ(r.sensitivities.size(), 4u);
  EXPECT_EQ(r.sensitivities[0].variable, "weight");
  EXPECT_EQ(r.sensitivities[0].unit, "ft per 1000 lb");
  EXPECT_EQ(r.sensitivities[1].variable, "runway_altitude");
  EXPECT_EQ(r.sensitivities[1].unit, "ft per 1000 ft");
  EXPECT_EQ(r.sensitivities[2].variable, "temperature");
  EXPECT_EQ(r.sensitivities[2].unit, "ft per deg F");
  EXPECT_EQ(r.sensitivities[3].variable, "headwind");
  EXPECT_EQ(r.sensitivities[3].unit, "ft per kt");
  EXPECT_TRUE(r.base_valid);
  EXPECT_EQ(r.base_status, "balanced");
  EXPECT_EQ(r.base_value_ft, solve_takeoff(*aircraft, reference::sample_conditions(), takeoff_rules)
                                 .balanced_field_length_ft);
  // base, 2 x 3 central, the temperature's own base (a MIL hot day lapses,
  // the temperature is held), 2 forward (the base serves as f0)
  EXPECT_EQ(r.solver_runs, 10);
}

// The signs of property_test.cpp, over seeded random conditions. A central
// difference that spans a discrete jump gives way to the one-sided one on
// the side clear of it, which must agree in sign too; only differences with
// changes on both sides (not valid) and second-order one-sided ones that span
// a jump (flagged) are skipped, and must be few.
TEST_F(AnalysesSensitivities, AgreeInSignWithTheProperties) {
  Draw d(21);
  constexpr int cases = 30;
  int skipped = 0, one_sided = 0, checked = 0;
  auto expect_sign = [&](const Sensitivity& s, int sign, int i) {
    ++checked;
    SCOPED_TRACE(::testing::Message() << s.variable << " " << i << ": " << s.note);
    if (s.spans_jump && !s.valid) {
      ++skipped;
      EXPECT_EQ(s.note, "discrete changes on both sides within the step: use a smaller step");
      EXPECT_EQ(s.value, 0);
      return;
    }
    EXPECT_TRUE(s.valid);
    if (s.spans_jump) {
      EXPECT_FALSE(s.note.empty());
      EXPECT_NE(s.scheme, DifferenceScheme::central);
      if (s.jump_ft == 0) {  // a second-order forward difference across a jump: only flagged
        ++skipped;
        return;
      }
      ++one_sided;
      EXPECT_NE(s.note.find("the slope is the " + std::string(to_string(s.scheme)) + " difference"),
                std::string::npos);
    }
    EXPECT_GT(sign * s.value, 0) << s.variable << " " << i;
  };
  for (int i = 0; i < cases; ++i) {
    const Conditions c = random_conditions(d);
    const SensitivityReport takeoff = takeoff_sensitivities(*aircraft, c, takeoff_rules);
    expect_sign(find(takeoff, "weight"), +1, i);
    expect_sign(find(takeoff, "headwind"), -1, i);
    const SensitivityReport stall = takeoff_sensitivities(*aircraft, c, stall_rules);
    expect_sign(find(stall, "runway_altitude"), +1, i);
    expect_sign(find(stall, "temperature"), +1, i);
    const SensitivityReport landing = landing_sensitivities(*aircraft, c, landing_rules);
    expect_sign(find(landing, "weight"), +1, i);
    expect_sign(find(landing, "headwind"), -1, i);
  }
  EXPECT_GE(one_sided, 1);
  EXPECT_LT(skipped, checked / 10) << skipped << " of " << checked;
}

// In faithful mode the sample case sits just above two 1% raises of the
// liftoff speed (one by weight, one by altitude and temperature). Each
// central difference spans one: the slope is the one-sided difference on the
// side clear of it, the solver's own figures differenced by hand, and the
// jump is told apart. While VMCA sets the liftoff speed, thinner air shortens
// the field between the raises (docs/method.md, "What the 1973 model leaves
// out").
TEST_F(AnalysesSensitivities, AtTheSampleCaseTheSlopesLookAwayFromTheLiftoffSpeedRaises) {
  const Conditions c = reference::sample_conditions();
  auto field = [&](auto change) {
    Conditions x = c;
    change(x);
    return solve_takeoff(*aircraft, x, takeoff_rules).balanced_field_length_ft;
  };
  auto weight = [&](double lb) { return field([&](Conditions& x) { x.weight_lb = lb; }); };
  auto altitude = [&](double ft) { return field([&](Conditions& x) { x.runway_altitude_ft = ft; }); };
  const double t0 = atmosphere(c.runway_altitude_ft, c.atmosphere).temperature_F;
  auto temperature = [&](double F) {
    return field([&](Conditions& x) { x.atmosphere = {DayType::user_temperature, F}; });
  };
  const double f0 = weight(c.weight_lb);
  const SensitivityReport r = takeoff_sensitivities(*aircraft, c, takeoff_rules);
  EXPECT_EQ(r.base_value_ft, f0);

  // Weight: the raise lies between 134,000 and 135,000 lb.
  const Sensitivity& w = find(r, "weight");
  EXPECT_TRUE(w.valid);
  EXPECT_TRUE(w.spans_jump);
  EXPECT_EQ(w.scheme, DifferenceScheme::forward);
  EXPECT_EQ(w.step, 1000);
  const double w_rise = weight(136000) - f0;
  EXPECT_EQ(w.value, w_rise / 1000 * 1000);
  EXPECT_GT(w.value, 0);
  EXPECT_EQ(w.jump_ft, (f0 - weight(134000)) - w_rise);
  EXPECT_GT(w.jump_ft, 20);
  EXPECT_EQ(w.note.rfind("a 1% raise of the liftoff speed lies between 134000 and 135000 lb (+", 0), 0u) << w.note;
  EXPECT_NE(w.note.find("the slope is the forward difference"), std::string::npos) << w.note;

  // Temperature about the day's 2,500 ft temperature, held: the raise lies
  // below it.
  const Sensitivity& t = find(r, "temperature");
  EXPECT_TRUE(t.valid);
  EXPECT_TRUE(t.spans_jump);
  EXPECT_EQ(t.scheme, DifferenceScheme::forward);
  const double t_base = temperature(t0), t_rise = temperature(t0 + 5) - t_base;
  EXPECT_EQ(t.value, t_rise / 5 * 1);
  EXPECT_LT(t.value, 0);
  EXPECT_EQ(t.jump_ft, (t_base - temperature(t0 - 5)) - t_rise);
  EXPECT_GT(t.jump_ft, 20);
  EXPECT_EQ(t.note.rfind("a 1% raise of the liftoff speed lies between ", 0), 0u) << t.note;
  EXPECT_NE(t.note.find(" deg F (+"), std::string::npos) << t.note;

  // Altitude: a raise lies on each side of 2,500 ft within 500 ft (2,000 and
  // 3,000 ft took one raise fewer and one more), so no slope at that step...
  const Sensitivity& a = find(r, "runway_altitude");
  EXPECT_FALSE(a.valid);
  EXPECT_TRUE(a.spans_jump);
  EXPECT_EQ(a.value, 0);
  EXPECT_EQ(a.jump_ft, 0);
  EXPECT_EQ(a.note, "discrete changes on both sides within the step: use a smaller step");

  // ... and at 250 ft the raise below 2,500 ft is told apart and the slope
  // above it is negative.
  SensitivitySteps fine;
  fine.altitude_ft = 250;
  const Sensitivity& a250 = find(takeoff_sensitivities(*aircraft, c, takeoff_rules, {}, fine), "runway_altitude");
  EXPECT_TRUE(a250.valid);
  EXPECT_TRUE(a250.spans_jump);
  EXPECT_EQ(a250.scheme, DifferenceScheme::forward);
  EXPECT_EQ(a250.step, 250);
  const double a_rise = altitude(2750) - f0;
  EXPECT_EQ(a250.value, a_rise / 250 * 1000);
  EXPECT_LT(a250.value, 0);
  EXPECT_EQ(a250.jump_ft, (f0 - altitude(2250)) - a_rise);
  EXPECT_GT(a250.jump_ft, 20);
  EXPECT_EQ(a250.note.rfind("a 1% raise of the liftoff speed lies between 2250 and 2500 ft (+", 0), 0u)
      << a250.note;

  // The headwind keeps its second-order forward difference from zero.
  const Sensitivity& hw = find(r, "headwind");
  EXPECT_TRUE(hw.valid);
  EXPECT_FALSE(hw.spans_jump);
  EXPECT_EQ(hw.jump_ft, 0);
}

// With the raise above the point the slope is the backward difference.
TEST_F(AnalysesSensitivities, ARaiseAboveThePointGivesTheBackwardDifference) {
  Conditions c = reference::sample_conditions();
  auto weight = [&](double lb) {
    Conditions x = c;
    x.weight_lb = lb;
    return solve_takeoff(*aircraft, x, takeoff_rules).balanced_field_length_ft;
  };
  c.weight_lb = 136000;  // the next raise lies between 136,000 and 137,000 lb
  const Sensitivity& w = find(takeoff_sensitivities(*aircraft, c, takeoff_rules), "weight");
  EXPECT_TRUE(w.valid);
  EXPECT_TRUE(w.spans_jump);
  EXPECT_EQ(w.scheme, DifferenceScheme::backward);
  EXPECT_STREQ(to_string(w.scheme), "backward");
  EXPECT_EQ(w.step, 1000);
  const double f0 = weight(136000), rise = f0 - weight(135000);
  EXPECT_EQ(w.value, rise / 1000 * 1000);
  EXPECT_GT(w.value, 0);
  EXPECT_EQ(w.jump_ft, weight(137000) - (f0 + rise));
  EXPECT_GT(w.jump_ft, 20);
  EXPECT_EQ(w.note.rfind("a 1% raise of the liftoff speed lies between 136000 and 137000 lb (+", 0), 0u) << w.note;
  EXPECT_NE(w.note.find("the slope is the backward difference"), std::string::npos) << w.note;
}

// Clear of the raises the central difference stands, with no jump.
TEST_F(AnalysesSensitivities, ClearOfTheRaisesTheDifferenceIsCentral) {
  Conditions c = reference::sample_conditions();
  c.weight_lb = 135500;  // 134,500 to 136,500 lb would span two raises; 134,500 to 136,000 none
  SensitivitySteps steps;
  steps.weight_lb = 500;
  const Sensitivity& w = find(takeoff_sensitivities(*aircraft, c, takeoff_rules, {}, steps), "weight");
  EXPECT_TRUE(w.valid);
  EXPECT_FALSE(w.spans_jump);
  EXPECT_EQ(w.scheme, DifferenceScheme::central);
  EXPECT_EQ(w.jump_ft, 0);
  EXPECT_TRUE(w.note.empty());
  auto weight = [&](double lb) {
    Conditions x = c;
    x.weight_lb = lb;
    return solve_takeoff(*aircraft, x, takeoff_rules).balanced_field_length_ft;
  };
  EXPECT_EQ(w.value, (weight(136000) - weight(135000)) / 1000 * 1000);
}

// The central differences are the solver's own figures: runs at the same two
// points give the same number, and runs at twice the step nearly so.
TEST_F(AnalysesSensitivities, AgreeWithDifferencesOfSingleRuns) {
  const Conditions c = reference::sample_conditions();
  const SensitivitySteps steps;
  const SensitivityReport takeoff = takeoff_sensitivities(*aircraft, c, stall_rules);
  const SensitivityReport landing = landing_sensitivities(*aircraft, c, landing_rules);
  struct Runs {
    std::optional<TakeoffResult> takeoff;
    std::optional<LandingResult> landing;
  };
  // A takeoff and a landing at every runway altitude x weight, altitude outer.
  auto matrix = [&](std::vector<double> weights_lb, std::vector<double> altitudes_ft) {
    std::vector<Runs> runs;
    for (double h : altitudes_ft)
      for (double w : weights_lb) {
        const Conditions at{w, h, c.headwind_kt, c.atmosphere};
        runs.push_back({solve_takeoff(*aircraft, at, stall_rules), solve_landing(*aircraft, at, landing_rules)});
      }
    return runs;
  };
  auto same_branch = [](const Runs& a, const Runs& b) {
    return std::abs(a.takeoff->liftoff_speed_factor - b.takeoff->liftoff_speed_factor) < 0.005 &&
           a.takeoff->liftoff_speed_set_by_stall == b.takeoff->liftoff_speed_set_by_stall &&
           std::abs(a.landing->approach_speed_factor - b.landing->approach_speed_factor) < 0.005;
  };
  auto check = [&](const char* variable, double h, double per, auto m1, auto m2) {
    SCOPED_TRACE(variable);
    const Sensitivity& t = find(takeoff, variable);
    const Sensitivity& l = find(landing, variable);
    ASSERT_TRUE(t.valid && l.valid);
    ASSERT_EQ(t.scheme, DifferenceScheme::central);
    const double t1 = (m1[1].takeoff->balanced_field_length_ft - m1[0].takeoff->balanced_field_length_ft) / (2 * h) * per;
    const double l1 = (m1[1].landing->total_distance_ft - m1[0].landing->total_distance_ft) / (2 * h) * per;
    EXPECT_NEAR(t.value, t1, 1e-9 * std::abs(t1));
    EXPECT_NEAR(l.value, l1, 1e-9 * std::abs(l1));
    if (!t.spans_jump && same_branch(m2[0], m2[1])) {
      const double t2 =
          (m2[1].takeoff->balanced_field_length_ft - m2[0].takeoff->balanced_field_length_ft) / (4 * h) * per;
      EXPECT_NEAR(t.value, t2, 0.1 * std::abs(t2));
    } else {
      ADD_FAILURE() << "the sample case is expected to be clear of jumps";
    }
    if (!l.spans_jump && same_branch(m2[0], m2[1])) {
      const double l2 = (m2[1].landing->total_distance_ft - m2[0].landing->total_distance_ft) / (4 * h) * per;
      EXPECT_NEAR(l.value, l2, 0.1 * std::abs(l2));
    }
  };
  const double w = c.weight_lb, hw = steps.weight_lb;
  check("weight", hw, 1000, matrix({w - hw, w + hw}, {c.runway_altitude_ft}),
        matrix({w - 2 * hw, w + 2 * hw}, {c.runway_altitude_ft}));
  const double a = c.runway_altitude_ft, ha = steps.altitude_ft;
  check("runway_altitude", ha, 1000, matrix({w}, {a - ha, a + ha}), matrix({w}, {a - 2 * ha, a + 2 * ha}));
}

// A MIL day's temperature is differenced about its value at the runway, held
// by a user temperature; a user day about its own temperature.
TEST_F(AnalysesSensitivities, TemperatureIsDifferencedAboutTheDaysTemperature) {
  const Conditions hot = reference::sample_conditions();
  const double t0 = atmosphere(hot.runway_altitude_ft, hot.atmosphere).temperature_F;
  auto field_at = [&](double temperature_F) {
    Conditions c = hot;
    c.atmosphere = {DayType::user_temperature, temperature_F};
    return solve_takeoff(*aircraft, c, stall_rules).balanced_field_length_ft;
  };
  const Sensitivity& s = find(takeoff_sensitivities(*aircraft, hot, stall_rules), "temperature");
  EXPECT_EQ(s.value, (field_at(t0 + 5) - field_at(t0 - 5)) / 10);
  EXPECT_GT(s.value, 0);

  Conditions user = hot;
  user.atmosphere = {DayType::user_temperature, 80};
  const Sensitivity& u = find(takeoff_sensitivities(*aircraft, user, stall_rules), "temperature");
  EXPECT_EQ(u.value, (field_at(85) - field_at(75)) / 10);
}

TEST_F(AnalysesSensitivities, HeadwindAtZeroUsesTheForwardScheme) {
  Conditions c = reference::sample_conditions();
  ASSERT_EQ(c.headwind_kt, 0);
  auto field_at = [&](double headwind_kt) {
    Conditions w = c;
    w.headwind_kt = headwind_kt;
    return solve_takeoff(*aircraft, w, takeoff_rules).balanced_field_length_ft;
  };
  const Sensitivity& s = find(takeoff_sensitivities(*aircraft, c, takeoff_rules), "headwind");
  EXPECT_EQ(s.scheme, DifferenceScheme::forward);
  EXPECT_EQ(s.step, 2);
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.value, (-3 * field_at(0) + 4 * field_at(2) - field_at(4)) / 4);
  EXPECT_LT(s.value, 0);

  c.headwind_kt = 10;
  const Sensitivity& central = find(takeoff_sensitivities(*aircraft, c, takeoff_rules), "headwind");
  EXPECT_EQ(central.scheme, DifferenceScheme::central);
  EXPECT_EQ(central.value, (field_at(12) - field_at(8)) / 4);
}

TEST_F(AnalysesSensitivities, AtTheTopOfTheAltitudeRangeTheDifferenceLooksDown) {
  Conditions c = reference::sample_conditions();
  c.runway_altitude_ft = 39800;  // +500 ft would pass the 40,000 ft runway limit
  const Sensitivity& s = find(landing_sensitivities(*aircraft, c, landing_rules), "runway_altitude");
  EXPECT_EQ(s.scheme, DifferenceScheme::forward);
  EXPECT_EQ(s.step, -500);
}

TEST_F(AnalysesSensitivities, InvalidStepsNameTheField) {
  SensitivitySteps steps;
  steps.temperature_F = 0;
  try {
    takeoff_sensitivities(*aircraft, reference::sample_conditions(), takeoff_rules, {}, steps);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "steps/temperature_F");
  }
}

void expect_same(const TakeoffResult& a, const TakeoffResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.balanced_field_length_ft, b.balanced_field_length_ft);
  EXPECT_EQ(a.continued_distance_ft, b.continued_distance_ft);
  EXPECT_EQ(a.aborted_distance_ft, b.aborted_distance_ft);
  EXPECT_EQ(a.v1_kt, b.v1_kt);
  EXPECT_EQ(a.vr_kt, b.vr_kt);
  EXPECT_EQ(a.vlof_kt, b.vlof_kt);
  EXPECT_EQ(a.climb_rate_at_liftoff_fpm, b.climb_rate_at_liftoff_fpm);
  EXPECT_EQ(a.balance_iterations, b.balance_iterations);
  EXPECT_EQ(a.warnings.size(), b.warnings.size());
}

void expect_same(const LandingResult& a, const LandingResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.total_distance_ft, b.total_distance_ft);
  EXPECT_EQ(a.air_distance_ft, b.air_distance_ft);
  EXPECT_EQ(a.ground_distance_ft, b.ground_distance_ft);
  EXPECT_EQ(a.approach_speed_kt, b.approach_speed_kt);
  EXPECT_EQ(a.touchdown_sink_rate_fpm, b.touchdown_sink_rate_fpm);
  EXPECT_EQ(a.warnings.size(), b.warnings.size());
}

ChartRequest chart_request() {
  ChartRequest r;
  r.weights_lb = {120000, 135000, 150000};
  r.runway_altitudes_ft = {0, 4000};
  r.atmospheres = {{DayType::standard, 59}, {DayType::hot, 59}};
  r.headwind_kt = 5;
  r.takeoff_distance_available_ft = 2800;
  r.landing_distance_available_ft = 1300;
  r.min_weight_lb = 100000;
  r.max_weight_lb = 160000;
  return r;
}

TEST_F(AnalysesChart, CurvesAreTheSolversRunsAltitudeOuter) {
  const ChartRequest request = chart_request();
  SolveOptions with_history;
  with_history.record_history = true;  // ignored: chart points are summaries
  const std::vector<ChartCurve> curves =
      chart_curves(*aircraft, request, &takeoff_rules, &landing_rules, with_history);
  ASSERT_EQ(curves.size(), 4u);
  size_t k = 0;
  for (double altitude_ft : request.runway_altitudes_ft) {
    for (const AtmosphereSpec& atmosphere : request.atmospheres) {
      const ChartCurve& curve = curves[k++];
      EXPECT_EQ(curve.runway_altitude_ft, altitude_ft);
      EXPECT_EQ(curve.atmosphere.day, atmosphere.day);
      ASSERT_EQ(curve.points.size(), request.weights_lb.size());
      for (size_t i = 0; i < curve.points.size(); ++i) {
        const ChartPoint& p = curve.points[i];
        EXPECT_EQ(p.weight_lb, request.weights_lb[i]);
        const Conditions c{p.weight_lb, altitude_ft, request.headwind_kt, atmosphere};
        ASSERT_TRUE(p.takeoff && p.landing);
        EXPECT_TRUE(p.takeoff->history.empty());
        EXPECT_TRUE(p.landing->history.empty());
        expect_same(*p.takeoff, solve_takeoff(*aircraft, c, takeoff_rules));
        expect_same(*p.landing, solve_landing(*aircraft, c, landing_rules));
      }
      WeightLimitQuery q;
      q.conditions = {0, altitude_ft, request.headwind_kt, atmosphere};
      q.min_weight_lb = request.min_weight_lb;
      q.max_weight_lb = request.max_weight_lb;
      q.distance_available_ft = *request.takeoff_distance_available_ft;
      ASSERT_TRUE(curve.takeoff_limit);
      EXPECT_EQ(curve.takeoff_limit->weight_lb, takeoff_weight_limit(*aircraft, q, takeoff_rules).weight_lb);
      EXPECT_TRUE(curve.takeoff_limit->result->history.empty());
      q.distance_available_ft = *request.landing_distance_available_ft;
      ASSERT_TRUE(curve.landing_limit);
      EXPECT_EQ(curve.landing_limit->weight_lb, landing_weight_limit(*aircraft, q, landing_rules).weight_lb);
    }
  }
}

TEST_F(AnalysesChart, TakeoffOnlyWithoutLimits) {
  ChartRequest request = chart_request();
  request.takeoff_distance_available_ft.reset();
  request.landing_distance_available_ft.reset();
  request.runway_altitudes_ft = {2500};
  request.atmospheres = {{DayType::user_temperature, 90}};
  const std::vector<ChartCurve> curves = chart_curves(*aircraft, request, &takeoff_rules, nullptr);
  ASSERT_EQ(curves.size(), 1u);
  ASSERT_EQ(curves[0].points.size(), 3u);
  EXPECT_TRUE(curves[0].points[0].takeoff);
  EXPECT_FALSE(curves[0].points[0].landing);
  EXPECT_FALSE(curves[0].takeoff_limit);
  EXPECT_FALSE(curves[0].landing_limit);
}

TEST_F(AnalysesChart, InvalidRequestsNameTheField) {
  auto field_of = [&](auto change) {
    ChartRequest r = chart_request();
    change(r);
    try {
      chart_curves(*aircraft, r, &takeoff_rules, &landing_rules);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return std::string("(none)");
  };
  EXPECT_EQ(field_of([](ChartRequest& r) { r.weights_lb.clear(); }), "weights_lb");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.runway_altitudes_ft.clear(); }), "runway_altitudes_ft");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.atmospheres.clear(); }), "atmospheres");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.min_weight_lb = 0; }), "min_weight_lb");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.max_weight_lb = 90000; }), "max_weight_lb");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.takeoff_distance_available_ft = -1; }),
            "takeoff_distance_available_ft");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.weights_lb[1] = -5; }), "weights_lb/1");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.runway_altitudes_ft[1] = 50000; }), "runway_altitudes_ft/1");
  EXPECT_EQ(field_of([](ChartRequest& r) { r.atmospheres[1] = {DayType::user_temperature, 500}; }),
            "atmospheres/1/temperature_F");
  ChartRequest no_limits = chart_request();
  no_limits.takeoff_distance_available_ft.reset();
  no_limits.landing_distance_available_ft.reset();
  no_limits.min_weight_lb = 0;  // unused without a distance available
  EXPECT_NO_THROW(chart_curves(*aircraft, no_limits, &takeoff_rules, &landing_rules));
}

}  // namespace
