// Properties over randomized but physical inputs (seeded, reproducible) on
// the sample aircraft.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <thread>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

// Uniform in [lo, hi) from mt19937's own output, the same on every platform.
class Draw {
 public:
  explicit Draw(uint32_t seed) : rng_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * (rng_() / 4294967296.0); }

 private:
  std::mt19937 rng_;
};

Conditions random_conditions(Draw& d) {
  Conditions c;
  c.weight_lb = d(105000, 150000);
  c.runway_altitude_ft = d(0, 8000);
  c.headwind_kt = d(0, 20);
  c.atmosphere = {DayType::user_temperature, d(40, 110)};
  return c;
}

bool balanced(const TakeoffResult& r) {
  return r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg;
}

class Properties : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules sample_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();
  // With VMCA out of the way the liftoff speed follows the stall speed, which
  // scales with density as a real aircraft's does. Under the sample's VMCA
  // (a true airspeed, and thrust tables that do not lapse) thinner air only
  // removes drag: docs/method.md, "What the 1973 model leaves out".
  TakeoffRules stall_rules = [] {
    TakeoffRules r = reference::sample_takeoff_rules();
    r.vmca_kt = 0;
    r.vmcg_kt = 40;
    return r;
  }();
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
