// The weight limit's TOLD limit: the heaviest weight for which the card
// has a decision speed S1 on the runway, and the bounds that meet there.
#include <gtest/gtest.h>

#include "milstol/planner.hpp"
#include "milstol/errors.hpp"
#include "milstol/reference_case.hpp"
#include "told_sample.hpp"

using namespace milstol;

namespace {

class ToldWeightLimit_ : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  ToldRules rules = fixtures::sample_told_rules();

  static WeightLimitQuery on_runway(double tora_ft) {
    WeightLimitQuery q;
    q.conditions = fixtures::sample_on_runway(tora_ft);
    q.min_weight_lb = 90000;
    q.max_weight_lb = 160000;
    return q;
  }
};

// There the bounds meet, and the critical field is the runway's length.
TEST_F(ToldWeightLimit_, IsTheHeaviestWeightWithADecisionSpeed) {
  const WeightLimitQuery q = on_runway(2500.0);
  const ToldWeightLimit w = told_weight_limit(*aircraft, q, rules);
  ASSERT_EQ(w.status, WeightLimitStatus::found);
  EXPECT_EQ(w.binding, BindingConstraint::decision_speed);
  EXPECT_NEAR(w.weight_lb, 136586.7, 1.0);
  EXPECT_LE(w.next_weight_lb - w.weight_lb, 1.0);
  ASSERT_TRUE(w.result);
  EXPECT_FALSE(w.result->landing);
  const DecisionSpeed& d = w.result->takeoff.decision;
  EXPECT_EQ(d.status, DecisionStatus::exists);
  EXPECT_LT(d.upper.kt - d.lower.kt, 0.01);
  EXPECT_EQ(w.lower_bound, LowerBound::minimum_go_speed);
  EXPECT_EQ(w.upper_bound, UpperBound::refusal_speed);
  EXPECT_NEAR(w.result->takeoff.critical_field_length.ft, 2500.0, 2.0);
  Conditions heavier = q.conditions;
  heavier.weight_lb = w.next_weight_lb;
  EXPECT_EQ(solve_told(*aircraft, heavier, rules).status, ToldStatus::no_decision_speed);
}

TEST_F(ToldWeightLimit_, ALongerRunwayTakesMoreWeight) {
  double previous_lb = 0;
  for (double tora_ft : {2500.0, 3000.0, 4000.0}) {
    const ToldWeightLimit w = told_weight_limit(*aircraft, on_runway(tora_ft), rules);
    ASSERT_EQ(w.status, WeightLimitStatus::found) << tora_ft;
    EXPECT_GT(w.weight_lb, previous_lb + 5000.0) << tora_ft;
    EXPECT_EQ(w.result->takeoff.decision.status, DecisionStatus::exists) << tora_ft;
    previous_lb = w.weight_lb;
  }
}

TEST_F(ToldWeightLimit_, TheEngineOutClimbRateCanBindToo) {
  WeightLimitQuery q = on_runway(4000.0);
  q.min_climb_rate_fpm = 0.0;
  const ToldWeightLimit w = told_weight_limit(*aircraft, q, rules);
  ASSERT_EQ(w.status, WeightLimitStatus::found);
  EXPECT_EQ(w.binding, BindingConstraint::climb_rate);
  EXPECT_FALSE(w.lower_bound);
  EXPECT_NEAR(w.result->takeoff.engine_out_climb.climb_rate_fpm, 0.0, 20.0);
  EXPECT_LT(w.weight_lb, told_weight_limit(*aircraft, on_runway(4000.0), rules).weight_lb);
}

TEST_F(ToldWeightLimit_, NeedsTheRunwayAvailable) {
  WeightLimitQuery q = on_runway(2500.0);
  q.conditions.runway->distances.takeoff_run_available_ft.reset();
  q.distance_available_ft = 2500.0;
  try {
    told_weight_limit(*aircraft, q, rules);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "runway/distances/takeoff_run_available_ft");
    EXPECT_EQ(e.rule(), "is needed for a TOLD card (the runway it is for)");
  }
}

}  // namespace
