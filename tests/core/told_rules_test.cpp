// How the TOLD card rounds, how S1 comes from its bounds, and the inputs a
// card refuses (each InvalidInput with its field and rule).
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/told.hpp"
#include "told_sample.hpp"

using namespace milstol;

namespace {

TEST(CardRounding, SpeedsRoundTowardTheSafeSideOfTheirLimit) {
  EXPECT_EQ(card_speed_kt(84.397, CardRounding::down), 84.0);
  EXPECT_EQ(card_speed_kt(79.934, CardRounding::up), 80.0);
  EXPECT_EQ(card_speed_kt(89.662, CardRounding::nearest), 90.0);
  EXPECT_EQ(card_speed_kt(89.462, CardRounding::nearest), 89.0);
  // A whole knot stays itself, also a search's last digits off it.
  EXPECT_EQ(card_speed_kt(65.0, CardRounding::up), 65.0);
  EXPECT_EQ(card_speed_kt(65.0 + 1e-9, CardRounding::up), 65.0);
  EXPECT_EQ(card_speed_kt(85.0 - 1e-9, CardRounding::down), 85.0);
  EXPECT_EQ(card_speed_kt(85.0 - 1e-3, CardRounding::down), 84.0);
}

TEST(CardRounding, DistancesRoundUpToTenFeet) {
  EXPECT_EQ(card_distance_ft(2405.41), 2410.0);
  EXPECT_EQ(card_distance_ft(2400.0), 2400.0);
  EXPECT_EQ(card_distance_ft(2400.0 + 1e-9), 2400.0);
  EXPECT_EQ(card_distance_ft(2400.01), 2410.0);
  EXPECT_EQ(card_distance_ft(1067.6), 1070.0);
}

TEST(CardRounding, TheCheckSpeedIsTenKnotsBelowS1DownToAWholeFive) {
  EXPECT_EQ(acceleration_check_speed_kt(84.397), 70.0);
  EXPECT_EQ(acceleration_check_speed_kt(85.0), 75.0);
  EXPECT_EQ(acceleration_check_speed_kt(85.0 - 1e-9), 75.0);  // S1 prints 85
  EXPECT_EQ(acceleration_check_speed_kt(84.99), 70.0);
  EXPECT_EQ(acceleration_check_speed_kt(89.662), 75.0);
  EXPECT_EQ(acceleration_check_speed_kt(12.0), 0.0);
}

TEST(DecisionSpeed, IsTheUpperBoundWhenTheBoundsDoNotCross) {
  DecisionSpeed d = decision_speed(65.0, 79.9, 84.4, 89.7, std::nullopt);
  EXPECT_EQ(d.status, DecisionStatus::exists);
  EXPECT_EQ(d.lower_set_by, LowerBound::minimum_go_speed);
  EXPECT_EQ(d.upper_set_by, UpperBound::refusal_speed);
  EXPECT_EQ(d.s1.kt, 84.4);
  EXPECT_EQ(d.s1.card_kt, 84.0);
  EXPECT_EQ(d.lower.card_kt, 80.0);
  EXPECT_EQ(d.shortfall_kt, 0.0);

  d = decision_speed(65.0, 34.9, 91.8, 89.7, 95.0);
  EXPECT_EQ(d.lower_set_by, LowerBound::vmcg);
  EXPECT_EQ(d.upper_set_by, UpperBound::rotation_speed);
  EXPECT_EQ(d.s1.kt, 89.7);

  d = decision_speed(65.0, 70.0, 84.4, 89.7, 81.2);
  EXPECT_EQ(d.upper_set_by, UpperBound::brake_energy_speed);
  EXPECT_EQ(d.s1.kt, 81.2);
}

TEST(DecisionSpeed, SaysByHowMuchItIsMissing) {
  DecisionSpeed d = decision_speed(65.0, 87.2, 78.0, 89.7, std::nullopt);
  EXPECT_EQ(d.status, DecisionStatus::none);
  EXPECT_NEAR(d.shortfall_kt, 9.2, 1e-12);
  EXPECT_EQ(d.s1.kt, 0.0);
  // A brake-energy speed below VMCG: VMCG against it.
  d = decision_speed(65.0, 40.0, 84.4, 89.7, 54.0);
  EXPECT_EQ(d.status, DecisionStatus::none);
  EXPECT_EQ(d.lower_set_by, LowerBound::vmcg);
  EXPECT_EQ(d.upper_set_by, UpperBound::brake_energy_speed);
  EXPECT_NEAR(d.shortfall_kt, 11.0, 1e-12);
  // No go speed up to VR: the lower bound is VR at least.
  d = decision_speed(65.0, std::nullopt, 73.4, 89.7, std::nullopt);
  EXPECT_EQ(d.status, DecisionStatus::no_go_speed);
  EXPECT_EQ(d.lower.kt, 89.7);
  EXPECT_NEAR(d.shortfall_kt, 16.3, 1e-12);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.field() + ": " + e.rule();
  }
  return "no error";
}

class ToldInputs : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions conditions = fixtures::sample_on_runway(2500.0);
  ToldRules rules = fixtures::sample_told_rules();
  std::string error(const Conditions& c, const ToldRules& r) const {
    return error_of([&] { solve_told(*aircraft, c, r); });
  }
};

TEST_F(ToldInputs, TheCardNeedsTheRunwayAvailable) {
  Conditions c = conditions;
  c.runway->distances.takeoff_run_available_ft.reset();
  EXPECT_EQ(error(c, rules), "runway/distances/takeoff_run_available_ft: is needed for a TOLD card (the runway it is for)");
  c.runway.reset();
  EXPECT_EQ(error(c, rules), "runway/distances/takeoff_run_available_ft: is needed for a TOLD card (the runway it is for)");
  c = conditions;
  c.runway->distances.takeoff_run_available_ft = -10.0;
  EXPECT_EQ(error(c, rules), "runway/distances/takeoff_run_available_ft: must be > 0 and at most 50000");
}

TEST_F(ToldInputs, TheRulesMustBeTheMilitarySet) {
  ToldRules r = rules;
  r.takeoff.standard = RuleSet::far_25;
  EXPECT_EQ(error(conditions, r),
            "takeoff_rules/standard: must be milstol-1973: a TOLD card is computed under the military rules");
  r = rules;
  r.landing->standard = RuleSet::far_25;
  EXPECT_EQ(error(conditions, r),
            "landing_rules/standard: must be milstol-1973: a TOLD card is computed under the military rules");
  r = rules;
  r.takeoff.vmcg_kt = 0.0;
  EXPECT_EQ(error(conditions, r), "takeoff_rules/vmcg_kt: must be > 0 and at most 400");
  r = rules;
  r.takeoff.screen_height_ft = 0.5;
  EXPECT_EQ(error(conditions, r), "takeoff_rules/screen_height_ft: must be between 1 and 1000");
  r = rules;
  r.landing->glide_slope_deg = 3.0;
  EXPECT_EQ(error(conditions, r).rfind("landing_rules/glide_slope_deg: ", 0), 0u);
}

TEST_F(ToldInputs, TheLandingWeightIsAWeightOfTheLanding) {
  ToldRules r = rules;
  r.landing_weight_lb = -5.0;
  EXPECT_EQ(error(conditions, r), "landing_weight_lb: must be > 0 and at most 5000000");
  r.landing_weight_lb = 100000.0;
  r.landing.reset();
  EXPECT_EQ(error(conditions, r), "landing_weight_lb: needs landing_rules (it is the landing's weight)");
}

TEST_F(ToldInputs, TheAircraftsBrakeAndTireLimits) {
  AircraftDefinition d = reference::sample_aircraft();
  const auto build_with = [&](BrakesAndTires b) {
    d.brakes_and_tires = b;
    return error_of([&] { Aircraft::build(d); });
  };
  EXPECT_EQ(build_with({0.0, 8, std::nullopt}),
            "brakes_and_tires/brake_energy_limit_ft_lb: must be between 10000 and 1000000000");
  EXPECT_EQ(build_with({std::numeric_limits<double>::infinity(), 8, std::nullopt}),
            "brakes_and_tires/brake_energy_limit_ft_lb: must be a finite number");
  EXPECT_EQ(build_with({2e6, 0, std::nullopt}), "brakes_and_tires/braked_wheels: must be a whole number from 1 to 64");
  EXPECT_EQ(build_with({2e6, std::nullopt, std::nullopt}),
            "brakes_and_tires/braked_wheels: is needed with brake_energy_limit_ft_lb (the brakes sharing it)");
  EXPECT_EQ(build_with({std::nullopt, 8, std::nullopt}),
            "brakes_and_tires/brake_energy_limit_ft_lb: is needed with braked_wheels");
  EXPECT_EQ(build_with({std::nullopt, std::nullopt, 20.0}), "brakes_and_tires/tire_speed_limit_kt: must be between 50 and 400");
  EXPECT_EQ(build_with({2e6, 8, 180.0}), "no error");
  EXPECT_EQ(build_with({}), "no error");  // each figure optional
  // Absent, the aircraft is as the 1973 deck defines it.
  EXPECT_EQ(AircraftDefinition{}.brakes_and_tires, std::nullopt);
}

}  // namespace
