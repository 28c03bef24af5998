// How the answers move with the conditions, over the sample aircraft.
#include <gtest/gtest.h>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

class Behaviour : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  TakeoffRules takeoff_rules = reference::sample_takeoff_rules();
  LandingRules landing_rules = reference::sample_landing_rules();

  double field(const Conditions& c) {
    const TakeoffResult r = solve_takeoff(*aircraft, c, takeoff_rules);
    EXPECT_TRUE(r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg)
        << to_string(r.status);
    return r.balanced_field_length_ft;
  }
  double landing(const Conditions& c) {
    const LandingResult r = solve_landing(*aircraft, c, landing_rules);
    EXPECT_EQ(r.status, LandingStatus::ok) << to_string(r.status);
    return r.total_distance_ft;
  }
};

TEST_F(Behaviour, FieldLengthGrowsWithWeight) {
  Conditions c = reference::sample_conditions();
  double previous = 0;
  for (double w : {115000.0, 125000.0, 135000.0, 145000.0}) {
    c.weight_lb = w;
    const double f = field(c);
    EXPECT_GT(f, previous) << w;
    previous = f;
  }
}

TEST_F(Behaviour, FieldLengthGrowsWithAltitude) {
  Conditions c = reference::sample_conditions();
  double previous = 0;
  for (double h : {0.0, 2500.0, 5000.0, 8000.0}) {
    c.runway_altitude_ft = h;
    const double f = field(c);
    EXPECT_GT(f, previous) << h;
    previous = f;
  }
}

TEST_F(Behaviour, FieldLengthGrowsWithTemperature) {
  Conditions c = reference::sample_conditions();
  c.atmosphere.day = DayType::user_temperature;
  double previous = 0;
  for (double t : {40.0, 70.0, 100.0, 120.0}) {
    c.atmosphere.temperature_F = t;
    const double f = field(c);
    EXPECT_GT(f, previous) << t;
    previous = f;
  }
  c.atmosphere.day = DayType::cold;
  const double cold = field(c);
  c.atmosphere.day = DayType::hot;
  EXPECT_GT(field(c), cold);
}

// A property of the 1973 model, not of the aircraft: the speeds are set in
// true airspeed by VMCA and the thrust tables are for one altitude, so while
// VMCA holds the liftoff speed, denser air only adds drag and the field
// grows slightly as the air cools. The ground-contact raises of VLO dominate
// as it warms (docs/method.md, "What the 1973 model leaves out").
TEST_F(Behaviour, AtAFixedLiftoffSpeedDenserAirLengthensTheRun) {
  Conditions c = reference::sample_conditions();
  c.atmosphere.day = DayType::user_temperature;
  c.atmosphere.temperature_F = 0;
  const TakeoffResult cold = solve_takeoff(*aircraft, c, takeoff_rules);
  c.atmosphere.temperature_F = 40;
  const TakeoffResult mild = solve_takeoff(*aircraft, c, takeoff_rules);
  EXPECT_EQ(cold.vlof_kt, mild.vlof_kt);
  EXPECT_GT(cold.balanced_field_length_ft, mild.balanced_field_length_ft);
  EXPECT_LT(cold.balanced_field_length_ft - mild.balanced_field_length_ft, 0.01 * mild.balanced_field_length_ft);
}

TEST_F(Behaviour, FieldLengthShrinksWithHeadwind) {
  Conditions c = reference::sample_conditions();
  double previous = 1e9;
  for (double v : {0.0, 5.0, 10.0, 20.0}) {
    c.headwind_kt = v;
    const double f = field(c);
    EXPECT_LT(f, previous) << v;
    previous = f;
  }
}

TEST_F(Behaviour, LandingDistanceGrowsWithWeightAndShrinksWithHeadwind) {
  Conditions c = reference::sample_conditions();
  double previous = 0;
  for (double w : {115000.0, 125000.0, 135000.0, 145000.0}) {
    c.weight_lb = w;
    const double d = landing(c);
    EXPECT_GT(d, previous) << w;
    previous = d;
  }
  c = reference::sample_conditions();
  const double calm = landing(c);
  c.headwind_kt = 15;
  EXPECT_LT(landing(c), calm);
}

TEST_F(Behaviour, SpeedsAreOrdered) {
  const TakeoffResult r = solve_takeoff(*aircraft, reference::sample_conditions(), takeoff_rules);
  EXPECT_LE(r.v1_kt, r.vr_kt);
  EXPECT_LE(r.vr_kt, r.vlof_kt);
  EXPECT_GE(r.v1_kt, takeoff_rules.vmcg_kt);
}

}  // namespace
