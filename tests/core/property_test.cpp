// Properties over randomized but physical inputs (seeded, reproducible) on
// the sample aircraft.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <thread>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "random_cases.hpp"

using namespace milstol;
using fixtures::balanced;
using fixtures::Draw;
using fixtures::random_conditions;

namespace {

class Properties : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules sample_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();
  TakeoffRules stall_rules = fixtures::stall_set_liftoff_rules();
  double field(const Conditions& c, const TakeoffRules& r) {
    const TakeoffResult t = solve_takeoff(*aircraft, c, r);
    EXPECT_TRUE(balanced(t)) << to_string(t.status);
    return t.balanced_field_length_ft;
  }
};

constexpr int cases = 60;

TEST_F(Properties, FieldGrowsWithWeight) {
  Draw d(1);
  for (int i = 0; i < cases; ++i) {
    Conditions c = random_conditions(d);
    const double base = field(c, sample_rules);
    c.weight_lb += 5000;
    EXPECT_GT(field(c, sample_rules), base) << i;
  }
}

TEST_F(Properties, FieldShrinksWithHeadwind) {
  Draw d(2);
  for (int i = 0; i < cases; ++i) {
    Conditions c = random_conditions(d);
    const double base = field(c, sample_rules);
    c.headwind_kt += 5;
    EXPECT_LT(field(c, sample_rules), base) << i;
  }
}

TEST_F(Properties, FieldGrowsWithAltitudeAndTemperatureWhenTheStallSpeedSetsLiftoff) {
  Draw d(3);
  for (int i = 0; i < cases; ++i) {
    Conditions c = random_conditions(d);
    const double base = field(c, stall_rules);
    Conditions higher = c;
    higher.runway_altitude_ft += 2000;
    EXPECT_GT(field(higher, stall_rules), base) << i;
    Conditions hotter = c;
    hotter.atmosphere.temperature_F += 20;
    EXPECT_GT(field(hotter, stall_rules), base) << i;
  }
}

TEST_F(Properties, LandingGrowsWithWeight) {
  Draw d(4);
  for (int i = 0; i < cases; ++i) {
    Conditions c = random_conditions(d);
    const LandingResult base = solve_landing(*aircraft, c, landing_rules);
    ASSERT_EQ(base.status, LandingStatus::ok);
    c.weight_lb += 5000;
    EXPECT_GT(solve_landing(*aircraft, c, landing_rules).total_distance_ft, base.total_distance_ft) << i;
  }
}

TEST_F(Properties, SpeedsOrderedAndBalanceWithinTolerance) {
  Draw d(5);
  for (int i = 0; i < cases; ++i) {
    const TakeoffResult t = solve_takeoff(*aircraft, random_conditions(d), sample_rules);
    ASSERT_TRUE(balanced(t));
    EXPECT_LE(t.v1_kt, t.vr_kt) << i;
    EXPECT_LE(t.vr_kt, t.vlof_kt) << i;
    if (t.status == TakeoffStatus::balanced)
      EXPECT_LE(std::abs(t.continued_distance_ft - t.aborted_distance_ft), 2.0) << i;
    else
      EXPECT_LE(t.continued_distance_ft, t.aborted_distance_ft) << i;
  }
}

TEST_F(Properties, DeterministicAcrossThreads) {
  Draw d(6);
  std::vector<Conditions> inputs;
  for (int i = 0; i < 40; ++i) inputs.push_back(random_conditions(d));
  std::vector<double> alone, together(inputs.size());
  for (const Conditions& c : inputs) alone.push_back(solve_takeoff(*aircraft, c, sample_rules).balanced_field_length_ft);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = t; i < inputs.size(); i += 4)
        together[i] = solve_takeoff(*aircraft, inputs[i], sample_rules).balanced_field_length_ft;
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(alone, together);  // bit for bit
}

}  // namespace
