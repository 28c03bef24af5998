// The braking coefficient on a reported surface: FAR 25.109(c)'s wet-runway
// method, the RCR and RCAM tables (ours, or the aircraft's), their
// precedence, and the stop from V1 on each.
#include <gtest/gtest.h>

#include "environment.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "surface_friction.hpp"
#include "takeoff_segments.hpp"

using namespace milstol;
using namespace milstol::detail;

namespace {

TEST(WetRunwayBraking, TheRegulationsCubicsAtTheirTirePressures) {
  // FAR 25.109(c)(1): at V = 0 the constant terms, at 100 kt the sums of the coefficients.
  EXPECT_DOUBLE_EQ(wet_runway_max_braking(0.0, 50.0), 0.883);
  EXPECT_DOUBLE_EQ(wet_runway_max_braking(0.0, 300.0), 0.614);
  EXPECT_NEAR(wet_runway_max_braking(100.0, 200.0), -0.0331 + 0.252 - 0.658 + 0.692, 1e-15);
  EXPECT_NEAR(wet_runway_max_braking(100.0, 100.0), -0.0437 + 0.320 - 0.805 + 0.804, 1e-15);
  const double x = 1.5;  // 150 kt at 300 psi
  EXPECT_NEAR(wet_runway_max_braking(150.0, 300.0), ((-0.0401 * x + 0.263) * x - 0.611) * x + 0.614, 1e-15);
  // Linear in pressure between the lines; held below 50 psi.
  EXPECT_NEAR(wet_runway_max_braking(80.0, 150.0),
              0.5 * (wet_runway_max_braking(80.0, 100.0) + wet_runway_max_braking(80.0, 200.0)), 1e-15);
  EXPECT_EQ(wet_runway_max_braking(80.0, 30.0), wet_runway_max_braking(80.0, 50.0));
  // Falls with speed and with tire pressure.
  EXPECT_GT(wet_runway_max_braking(60.0, 200.0), wet_runway_max_braking(120.0, 200.0));
  EXPECT_GT(wet_runway_max_braking(120.0, 100.0), wet_runway_max_braking(120.0, 300.0));
}

TEST(WetRunwayBraking, AntiskidEfficiencies) {
  // FAR 25.109(c)(2).
  EXPECT_EQ(antiskid_efficiency(AntiskidSystem::on_off), 0.30);
  EXPECT_EQ(antiskid_efficiency(AntiskidSystem::quasi_modulating), 0.50);
  EXPECT_EQ(antiskid_efficiency(AntiskidSystem::fully_modulating), 0.80);
}

Surface surface_with(auto set) {
  Surface s;
  set(s);
  return s;
}

TEST(SurfaceBraking, ReportsMapThroughTheDefaultTablesCappedAtDry) {
  const AircraftDefinition a = reference::sample_aircraft();
  const double dry = 0.30;
  EXPECT_EQ(surface_braking(a, std::nullopt, dry).source, "rules");
  EXPECT_EQ(surface_braking(a, std::nullopt, dry).braking.coefficient, dry);
  const SurfaceBraking d = surface_braking(a, surface_with([](Surface& s) { s.condition = SurfaceCondition::dry; }), dry);
  EXPECT_EQ(d.braking.coefficient, dry);
  EXPECT_FALSE(d.wet);
  const SurfaceBraking rcr12 = surface_braking(a, surface_with([](Surface& s) { s.rcr = 12; }), dry);
  EXPECT_NEAR(rcr12.braking.coefficient, dry * 12.0 / 23.0, 1e-15);
  EXPECT_TRUE(rcr12.wet);
  EXPECT_EQ(surface_braking(a, surface_with([](Surface& s) { s.rcr = 26; }), dry).braking.coefficient, dry);
  EXPECT_FALSE(surface_braking(a, surface_with([](Surface& s) { s.rcr = 23; }), dry).wet);
  EXPECT_EQ(surface_braking(a, surface_with([](Surface& s) { s.rcam = 6; }), dry).braking.coefficient, dry);
  EXPECT_EQ(surface_braking(a, surface_with([](Surface& s) { s.rcam = 3; }), dry).braking.coefficient, 0.12);
  EXPECT_EQ(surface_braking(a, surface_with([](Surface& s) { s.rcam = 1; }), dry).braking.coefficient, 0.04);
  // Capped at a low dry coefficient.
  EXPECT_EQ(surface_braking(a, surface_with([](Surface& s) { s.rcam = 5; }), 0.15).braking.coefficient, 0.15);
  const SurfaceBraking wet = surface_braking(a, surface_with([](Surface& s) { s.condition = SurfaceCondition::wet; }), dry);
  EXPECT_TRUE(wet.braking.wet_curve);
  EXPECT_EQ(wet.braking.tire_pressure_psi, 200.0);
  EXPECT_EQ(wet.braking.antiskid_efficiency, 0.80);
  EXPECT_NEAR(wet.braking.at(100.0), 0.8 * wet_runway_max_braking(100.0, 200.0), 1e-15);
  EXPECT_EQ(wet.braking.at(0.0), dry);  // 0.8 x 0.692 = 0.55, capped at dry
}

TEST(SurfaceBraking, PrecedenceExplicitThenRcamThenRcrThenCondition) {
  const AircraftDefinition a = reference::sample_aircraft();
  Surface s;
  s.condition = SurfaceCondition::dry;
  s.rcr = 10;
  s.rcam = 2;
  s.braking_friction = 0.22;
  EXPECT_EQ(surface_braking(a, s, 0.3).source, "explicit");
  EXPECT_EQ(surface_braking(a, s, 0.3).braking.coefficient, 0.22);
  EXPECT_FALSE(surface_braking(a, s, 0.3).wet);  // wetness from the condition when given
  s.braking_friction.reset();
  EXPECT_EQ(surface_braking(a, s, 0.3).source, "rcam 2");
  s.rcam.reset();
  EXPECT_EQ(surface_braking(a, s, 0.3).source, "rcr 10");
  s.rcr.reset();
  EXPECT_EQ(surface_braking(a, s, 0.3).source, "dry");
  s.condition.reset();
  s.rcam = 4;
  EXPECT_TRUE(surface_braking(a, s, 0.3).wet);  // no condition: the code says
}

TEST(SurfaceBraking, TheAircraftsTablesOverrideOurs) {
  AircraftDefinition a = reference::sample_aircraft();
  a.surface_friction = SurfaceFrictionData{};
  SurfaceFrictionData& t = *a.surface_friction;
  t.dry_braking_friction = 0.45;
  t.rcr = {5, 12, 23};
  t.rcr_braking_friction = {0.10, 0.25, 0.45};
  t.rcam_braking_friction = {0.05, 0.10, 0.15, 0.20, 0.25};
  t.max_tire_pressure_psi = 100.0;
  t.antiskid = AntiskidSystem::quasi_modulating;
  ASSERT_NO_THROW(validate(a));
  auto mu = [&](auto set) { return surface_braking(a, surface_with(set), 0.30).braking; };
  EXPECT_EQ(mu([](Surface& s) { s.condition = SurfaceCondition::dry; }).coefficient, 0.45);
  EXPECT_NEAR(mu([](Surface& s) { s.rcr = 8; }).coefficient, 0.10 + 3.0 / 7.0 * 0.15, 1e-15);
  EXPECT_EQ(mu([](Surface& s) { s.rcr = 2; }).coefficient, 0.10);  // held beyond the table
  EXPECT_EQ(mu([](Surface& s) { s.rcam = 2; }).coefficient, 0.10);
  EXPECT_EQ(mu([](Surface& s) { s.rcam = 6; }).coefficient, 0.45);
  const Braking wet = mu([](Surface& s) { s.condition = SurfaceCondition::wet; });
  EXPECT_EQ(wet.tire_pressure_psi, 100.0);
  EXPECT_EQ(wet.antiskid_efficiency, 0.50);
  t.antiskid_efficiency = 0.9;  // demonstrated
  EXPECT_EQ(mu([](Surface& s) { s.condition = SurfaceCondition::wet; }).antiskid_efficiency, 0.9);
  // Without a surface report the rules' coefficient stays (the 1973 behaviour).
  EXPECT_EQ(surface_braking(a, std::nullopt, 0.30).braking.coefficient, 0.30);
}

// The stop from a speed, engine out, with the 1973 abort procedure (1 s at
// the engine-out thrust, idle, brakes, dumpers and reverse 2 s later).
class StopProbe : TakeoffSegments {
 public:
  StopProbe(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules, const SolveOptions& o)
      : TakeoffSegments(aircraft, env, rules, o) {}
  double stop_from(double airspeed_fps) {
    start_from_rest(Engines::one_out);
    s_.xe_dot = airspeed_fps;
    if (!stop({rules_.reaction_time_s, rules_.braking_delay_s, true})) return -1.0;
    return s_.xe_ft;
  }
};

class SurfaceStop : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules rules = reference::sample_takeoff_rules();
  SolveOptions options;
  double v1_fps = 82.49 * constants::fps_per_knot;

  double stop_on(const std::optional<Surface>& surface) {
    Conditions c = reference::sample_conditions();
    c.runway = Runway{};
    c.runway->surface = surface;
    const RunEnvironment env =
        resolve_environment(*aircraft, c, RuleSet::milstol_1973, std::nullopt, rules.braking_friction);
    StopProbe probe(*aircraft, env, rules, options);
    return probe.stop_from(v1_fps);
  }
};

TEST_F(SurfaceStop, BrakingDistanceFromV1IsOrderedDryWetRcr5Rcam1) {
  for (const Accuracy mode : {Accuracy::faithful, Accuracy::converged}) {
    options.accuracy.mode = mode;
    const double dry = stop_on(surface_with([](Surface& s) { s.condition = SurfaceCondition::dry; }));
    const double wet = stop_on(surface_with([](Surface& s) { s.condition = SurfaceCondition::wet; }));
    const double rcr5 = stop_on(surface_with([](Surface& s) { s.rcr = 5; }));
    const double rcam1 = stop_on(surface_with([](Surface& s) { s.rcam = 1; }));
    EXPECT_GT(dry, 500.0);
    EXPECT_LT(dry, wet);
    EXPECT_LT(wet, rcr5);
    EXPECT_LT(rcr5, rcam1);
    // Dry is the rules' coefficient, as without a report.
    EXPECT_EQ(dry, stop_on(std::nullopt));
  }
}

TEST_F(SurfaceStop, TheWetCoefficientFollowsTheGroundSpeed) {
  // Braking starts at about 75 kt ground speed and ends at rest: the wet
  // stop lies between constant coefficients equal to the curve's value at
  // 75 kt (lowest) and its cap (highest).
  const double wet = stop_on(surface_with([](Surface& s) { s.condition = SurfaceCondition::wet; }));
  const double at_75 = 0.8 * wet_runway_max_braking(75.0, 200.0);
  const double low = stop_on(surface_with([&](Surface& s) { s.braking_friction = at_75; }));
  const double high = stop_on(surface_with([](Surface& s) { s.braking_friction = 0.30; }));
  EXPECT_LT(wet, low);
  EXPECT_GT(wet, high);
}

}  // namespace
