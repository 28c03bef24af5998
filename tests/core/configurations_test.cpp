// Every powered-lift configuration (JFIG 1, 2, 3) through takeoff and landing.
#include <gtest/gtest.h>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "test_aircraft.hpp"

using namespace milstol;

namespace {

struct Case {
  const char* name;
  AircraftDefinition (*definition)();
  double weight_lb;
};

class Configurations : public ::testing::TestWithParam<Case> {};

TEST_P(Configurations, TakeoffBalancesAndLandingStops) {
  const auto aircraft = Aircraft::build(GetParam().definition());
  Conditions c;
  c.weight_lb = GetParam().weight_lb;
  c.runway_altitude_ft = 1000;
  SolveOptions options;
  options.record_history = true;
  const TakeoffResult t = solve_takeoff(*aircraft, c, fixtures::test_takeoff_rules(), options);
  ASSERT_TRUE(t.status == TakeoffStatus::balanced || t.status == TakeoffStatus::balanced_at_vmcg)
      << to_string(t.status) << (t.warnings.empty() ? "" : ": " + t.warnings.back().message);
  EXPECT_GT(t.balanced_field_length_ft, 500);
  EXPECT_LT(t.balanced_field_length_ft, 10000);
  EXPECT_LE(t.v1_kt, t.vr_kt + 1e-9);
  EXPECT_LE(t.vr_kt, t.vlof_kt);
  EXPECT_FALSE(t.history.empty());

  const LandingResult l = solve_landing(*aircraft, c, fixtures::test_landing_rules(), options);
  ASSERT_EQ(l.status, LandingStatus::ok) << to_string(l.status)
                                          << (l.warnings.empty() ? "" : ": " + l.warnings.back().message);
  EXPECT_GT(l.total_distance_ft, 300);
  EXPECT_LT(l.total_distance_ft, 8000);
  EXPECT_NEAR(l.total_distance_ft, l.air_distance_ft + l.ground_distance_ft, 1e-9);
  EXPECT_GE(l.approach_speed_kt, l.stall_speed_kt * 1.1 - 1e-9);
}

INSTANTIATE_TEST_SUITE_P(AllThree, Configurations,
                         ::testing::Values(Case{"mechanical_flap", &fixtures::mechanical_flap_aircraft, 100000},
                                           Case{"externally_blown", &reference::sample_aircraft, 135000},
                                           Case{"internally_blown", &fixtures::internally_blown_aircraft, 90000}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
