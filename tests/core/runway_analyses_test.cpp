// The planner analyses with the runway inputs and the rule sets: the weight
// limit naming the declared distance, gradient or crosswind that binds, and
// fitting it when fed back; sensitivities to slope, wind speed and surface;
// charts over a declared runway.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

bool names(const std::vector<BindingConstraint>& limits, BindingConstraint b) {
  return std::find(limits.begin(), limits.end(), b) != limits.end();
}

class RunwayAnalyses : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules far_takeoff = [] {
    TakeoffRules r = reference::sample_takeoff_rules();
    r.standard = RuleSet::far_25;
    return r;
  }();
  LandingRules far_landing = [] {
    LandingRules r = reference::sample_landing_rules();
    r.standard = RuleSet::far_25;
    return r;
  }();

  WeightLimitQuery query(double tora_ft, double stopway_ft, double clearway_ft) const {
    WeightLimitQuery q;
    q.conditions = reference::sample_conditions();
    q.conditions.runway = Runway{};
    q.conditions.runway->distances.takeoff_run_available_ft = tora_ft;
    q.conditions.runway->distances.stopway_ft = stopway_ft;
    q.conditions.runway->distances.clearway_ft = clearway_ft;
    q.min_weight_lb = 90000;
    q.max_weight_lb = 135000;
    return q;
  }
};

// Fed back, the weight's takeoff fits every declared distance and comes
// within 1 ft of each one the answer names.
void expect_fits_what_it_names(const Far25Takeoff& f, const TakeoffWeightLimit& limit) {
  ASSERT_TRUE(f.takeoff_run && f.takeoff_distance && f.accelerate_stop);
  EXPECT_TRUE(f.fits_declared_distances);
  ASSERT_TRUE(f.declared_fit);
  const auto check = [&](BindingConstraint b, double excess_ft) {
    EXPECT_LE(excess_ft, 0.0) << to_string(b);
    if (names(limit.binding_limits, b)) {
      EXPECT_GT(excess_ft, -1.0) << to_string(b);
    }
  };
  check(BindingConstraint::takeoff_run_available, f.declared_fit->takeoff_run_excess_ft);
  check(BindingConstraint::takeoff_distance_available, f.declared_fit->takeoff_distance_excess_ft);
  check(BindingConstraint::accelerate_stop_distance_available, f.declared_fit->accelerate_stop_excess_ft);
}

TEST_F(RunwayAnalyses, TheFar25WeightLimitFedBackFitsEveryDeclaredDistanceItNames) {
  for (const auto& [tora, stopway, clearway] :
       std::vector<std::tuple<double, double, double>>{{2800, 0, 0}, {2700, 300, 0}, {2600, 100, 500}}) {
    const WeightLimitQuery q = query(tora, stopway, clearway);
    const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, q, far_takeoff);
    ASSERT_EQ(limit.status, WeightLimitStatus::found) << tora;
    ASSERT_FALSE(limit.binding_limits.empty());
    EXPECT_EQ(limit.binding_limits.front(), limit.binding);
    EXPECT_TRUE(limit.binding == BindingConstraint::takeoff_run_available ||
                limit.binding == BindingConstraint::takeoff_distance_available ||
                limit.binding == BindingConstraint::accelerate_stop_distance_available)
        << to_string(limit.binding);
    Conditions c = q.conditions;
    c.weight_lb = limit.weight_lb;
    const TakeoffResult t = solve_takeoff(*aircraft, c, far_takeoff);
    ASSERT_TRUE(t.far25);
    expect_fits_what_it_names(*t.far25, limit);
    // The bracket's heavier end does not fit.
    c.weight_lb = limit.next_weight_lb;
    const TakeoffResult heavier = solve_takeoff(*aircraft, c, far_takeoff);
    ASSERT_TRUE(heavier.far25);
    const Far25Takeoff& h = *heavier.far25;
    const bool heavier_fits = h.fits_declared_distances && h.second_segment.meets;
    EXPECT_FALSE(heavier_fits);
  }
}

TEST_F(RunwayAnalyses, ABalancedV1BindsTheTakeoffDistanceAndTheAccelerateStopTogether) {
  const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, query(2800, 0, 0), far_takeoff);
  EXPECT_TRUE(names(limit.binding_limits, BindingConstraint::takeoff_distance_available));
  EXPECT_TRUE(names(limit.binding_limits, BindingConstraint::accelerate_stop_distance_available));
}

TEST_F(RunwayAnalyses, OnALongRunwayTheClimbGradientBinds) {
  const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, query(9000, 0, 0), far_takeoff);
  ASSERT_EQ(limit.status, WeightLimitStatus::found);
  EXPECT_EQ(limit.binding, BindingConstraint::climb_gradient);
  Conditions c = query(9000, 0, 0).conditions;
  c.weight_lb = limit.weight_lb;
  const TakeoffResult t = solve_takeoff(*aircraft, c, far_takeoff);
  ASSERT_TRUE(t.far25);
  const Far25Takeoff& f = *t.far25;
  EXPECT_TRUE(f.second_segment.meets);
  EXPECT_LT(f.second_segment.gradient_percent - f.second_segment.required_percent, 0.01);
}

TEST_F(RunwayAnalyses, TheLandingWeightLimitFitsTheRequiredDistanceToTheLda) {
  WeightLimitQuery q;
  q.conditions = reference::sample_conditions();
  q.conditions.runway = Runway{};
  q.conditions.runway->distances.landing_distance_available_ft = 2300;
  q.min_weight_lb = 90000;
  q.max_weight_lb = 150000;
  const LandingWeightLimit limit = landing_weight_limit(*aircraft, q, far_landing);
  ASSERT_EQ(limit.status, WeightLimitStatus::found);
  EXPECT_EQ(limit.binding, BindingConstraint::landing_distance_available);
  Conditions c = q.conditions;
  c.weight_lb = limit.weight_lb;
  const LandingResult l = solve_landing(*aircraft, c, far_landing);
  ASSERT_TRUE(l.far25 && l.far25->landing_distance_available);
  EXPECT_TRUE(l.far25->landing_distance_available->fits);
  if (!limit.distance_jumps) {
    EXPECT_GT(l.far25->required_landing_distance_ft, 2300 - 1.0);
  }
}

TEST_F(RunwayAnalyses, The1973SetHeldAgainstADeclaredRunwayNamesTheTakeoffRun) {
  WeightLimitQuery q = query(2500, 0, 0);
  q.max_weight_lb = 150000;
  const TakeoffWeightLimit limit = takeoff_weight_limit(*aircraft, q, reference::sample_takeoff_rules());
  ASSERT_EQ(limit.status, WeightLimitStatus::found);
  EXPECT_EQ(limit.binding, BindingConstraint::takeoff_run_available);
  ASSERT_TRUE(limit.result);
  EXPECT_LE(limit.result->balanced_field_length_ft, 2500.0);
  // The same as the 1973 query with the runway's length given directly.
  WeightLimitQuery direct = q;
  direct.conditions.runway.reset();
  direct.distance_available_ft = 2500;
  EXPECT_EQ(takeoff_weight_limit(*aircraft, direct, reference::sample_takeoff_rules()).weight_lb, limit.weight_lb);
  // Not both.
  q.distance_available_ft = 2500;
  EXPECT_THROW(takeoff_weight_limit(*aircraft, q, reference::sample_takeoff_rules()), InvalidInput);
}

TEST_F(RunwayAnalyses, ACrosswindBeyondTheLimitFitsNoWeight) {
  AircraftDefinition d = reference::sample_aircraft();
  d.max_crosswind_kt = 15;
  const auto limited = Aircraft::build(d);
  WeightLimitQuery q = query(3000, 0, 0);
  q.conditions.runway->heading_deg = 360;
  q.conditions.wind = Wind{90.0, 20.0};
  const TakeoffWeightLimit t = takeoff_weight_limit(*limited, q, far_takeoff);
  EXPECT_EQ(t.status, WeightLimitStatus::none_fits);
  EXPECT_EQ(t.binding, BindingConstraint::crosswind);
  q.conditions.runway->distances = {};
  q.conditions.runway->distances.landing_distance_available_ft = 3000;
  EXPECT_EQ(landing_weight_limit(*limited, q, far_landing).binding, BindingConstraint::crosswind);
}

TEST_F(RunwayAnalyses, SensitivitiesToSlopeWindSpeedAndSurface) {
  Conditions c = reference::sample_conditions();
  c.weight_lb = 110000;
  c.runway = Runway{};
  c.runway->heading_deg = 180;
  c.runway->slope_percent = 1.0;
  c.runway->surface = Surface{};
  c.runway->surface->rcam = 3;
  c.wind = Wind{200.0, 10.0};
  const TakeoffRules military = reference::sample_takeoff_rules();
  const SensitivityReport r = takeoff_sensitivities(*aircraft, c, military);
  ASSERT_EQ(r.sensitivities.size(), 7u);
  auto get = [&](const char* v) {
    for (const Sensitivity& s : r.sensitivities)
      if (s.variable == v) return s;
    ADD_FAILURE() << v;
    return Sensitivity{};
  };
  const Sensitivity slope = get("runway_slope");
  ASSERT_TRUE(slope.valid) << slope.note;
  EXPECT_EQ(slope.unit, "ft per percent");
  EXPECT_GT(slope.value, 0.0);  // uphill lengthens it
  auto field = [&](Conditions x) { return solve_takeoff(*aircraft, x, military).balanced_field_length_ft; };
  if (slope.scheme == DifferenceScheme::central) {
    Conditions up = c, down = c;
    up.runway->slope_percent = 1.5;
    down.runway->slope_percent = 0.5;
    EXPECT_NEAR(slope.value, (field(up) - field(down)) / 1.0, 1e-9);
  }
  const Sensitivity wind = get("wind_speed");
  ASSERT_TRUE(wind.valid) << wind.note;
  EXPECT_LT(wind.value, 0.0);  // a headwind 20 deg off the nose shortens it
  const Sensitivity surface = get("surface");
  ASSERT_TRUE(surface.valid) << surface.note;
  EXPECT_EQ(surface.scheme, DifferenceScheme::comparison);
  Conditions dry = c;
  dry.runway->surface = Surface{};
  dry.runway->surface->condition = SurfaceCondition::dry;
  EXPECT_NEAR(surface.value, field(c) - field(dry), 1e-9);
  EXPECT_GT(surface.value, 50.0);  // medium braking action: 62 ft
  // Under far-25 a lower V1 and the 15 ft screen can keep the wet field at
  // the dry one's (25.113(b)(1) then sets it): the comparison says so.
  const Sensitivity civil = [&] {
    for (const Sensitivity& s : takeoff_sensitivities(*aircraft, c, far_takeoff).sensitivities)
      if (s.variable == "surface") return s;
    return Sensitivity{};
  }();
  ASSERT_TRUE(civil.valid);
  EXPECT_GE(civil.value, -0.1);
  // Without runway inputs the 1973 report's four.
  EXPECT_EQ(takeoff_sensitivities(*aircraft, reference::sample_conditions(), reference::sample_takeoff_rules())
                .sensitivities.size(),
            4u);
}

// (A grid of single runs takes the runway through each case's Conditions:
// the core has no grid call of its own, see solver.hpp.)
TEST_F(RunwayAnalyses, ChartsTakeTheRunway) {
  Runway runway;
  runway.slope_percent = 1.0;
  runway.distances.takeoff_run_available_ft = 2800;
  ChartRequest chart;
  chart.weights_lb = {100000, 110000};
  chart.runway_altitudes_ft = {2500};
  chart.atmospheres = {{DayType::hot}};
  chart.runway = runway;
  chart.min_weight_lb = 90000;
  chart.max_weight_lb = 135000;
  const std::vector<ChartCurve> curves = chart_curves(*aircraft, chart, &far_takeoff, nullptr);
  ASSERT_EQ(curves.size(), 1u);
  ASSERT_TRUE(curves[0].takeoff_limit);  // from the declared TORA
  WeightLimitQuery q;
  q.conditions = reference::sample_conditions();
  q.conditions.runway = runway;
  q.min_weight_lb = 90000;
  q.max_weight_lb = 135000;
  EXPECT_EQ(curves[0].takeoff_limit->weight_lb, takeoff_weight_limit(*aircraft, q, far_takeoff).weight_lb);
  chart.takeoff_distance_available_ft = 2800;  // and a length as well: refused
  EXPECT_THROW(chart_curves(*aircraft, chart, &far_takeoff, nullptr), InvalidInput);
}

}  // namespace
