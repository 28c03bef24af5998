// The far-25 landing: from the screen height with an optional flare, the
// devices armed from touchdown, the operating factors of 14 CFR 121.195
// against the landing distance available, VREF's margins.
#include <gtest/gtest.h>

#include <cmath>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

using namespace milstol;

namespace {

class Far25Landing_ : public ::testing::Test {
 protected:
  std::shared_ptr<const Aircraft> aircraft = Aircraft::build(reference::sample_aircraft());
  Conditions sample = reference::sample_conditions();
  LandingRules military = reference::sample_landing_rules();
  LandingRules far = [] {
    LandingRules r = reference::sample_landing_rules();
    r.standard = RuleSet::far_25;
    return r;
  }();

  LandingResult solve(const Conditions& c, const LandingRules& r, Accuracy mode = Accuracy::faithful) {
    SolveOptions o;
    o.accuracy.mode = mode;
    const LandingResult l = solve_landing(*aircraft, c, r, o);
    EXPECT_EQ(l.status, LandingStatus::ok) << to_string(l.status);
    return l;
  }
  Conditions on(SurfaceCondition condition, std::optional<double> lda_ft = std::nullopt) const {
    Conditions c = sample;
    c.runway = Runway{};
    c.runway->surface = Surface{};
    c.runway->surface->condition = condition;
    c.runway->distances.landing_distance_available_ft = lda_ft;
    return c;
  }
};

TEST_F(Far25Landing_, DryRequiredDistanceIsTheLandingDistanceOver06) {
  const LandingResult l = solve(on(SurfaceCondition::dry, 2500.0), far);
  ASSERT_TRUE(l.far25);
  const Far25Landing& f = *l.far25;
  EXPECT_EQ(f.screen_height_ft, 50.0);
  EXPECT_EQ(f.landing_distance_ft, l.total_distance_ft);
  EXPECT_EQ(f.dry_landing_distance_ft, f.landing_distance_ft);
  EXPECT_NEAR(f.required_landing_distance_ft, f.landing_distance_ft / 0.6, 1e-9);
  EXPECT_FALSE(f.reverse_thrust_credited);
  ASSERT_TRUE(f.landing_distance_available);
  EXPECT_EQ(f.landing_distance_available->available_ft, 2500.0);
  EXPECT_EQ(f.landing_distance_available->fits, f.required_landing_distance_ft <= 2500.0);
  const LandingResult short_lda = solve(on(SurfaceCondition::dry, f.required_landing_distance_ft - 1.0), far);
  EXPECT_FALSE(short_lda.far25->landing_distance_available->fits);
}

TEST_F(Far25Landing_, WetRequiredDistanceIs115PercentOfTheDryRequirement) {
  const LandingResult wet = solve(on(SurfaceCondition::wet, 3000.0), far);
  const LandingResult dry = solve(on(SurfaceCondition::dry), far);
  const Far25Landing& f = *wet.far25;
  EXPECT_TRUE(f.reverse_thrust_credited);
  EXPECT_EQ(f.dry_landing_distance_ft, dry.total_distance_ft);
  EXPECT_NEAR(f.operating_factor, 1.15 / 0.6, 1e-12);
  EXPECT_NEAR(f.required_landing_distance_ft, 1.15 * dry.far25->required_landing_distance_ft, 1e-9);
  // The distance on the wet runway itself (reverse credited) is reported beside it.
  EXPECT_EQ(f.landing_distance_ft, wet.total_distance_ft);
  EXPECT_NE(f.landing_distance_ft, f.dry_landing_distance_ft);
}

TEST_F(Far25Landing_, DevicesAreArmedFromTouchdownNotFromNosedown) {
  // Reverse thrust out of the way (its delay past the stop) in both sets,
  // so that they differ only in when the dumpers and brakes come on.
  LandingRules early = military;
  early.dumper_delay_s = early.brake_delay_s = 0.3;  // before the nosedown at 0.54 s
  early.reverse_delay_s = 60.0;
  LandingRules early_far = early;
  early_far.standard = RuleSet::far_25;
  const LandingResult m = solve(sample, early, Accuracy::converged);
  const LandingResult f = solve(sample, early_far, Accuracy::converged);
  EXPECT_NEAR(f.air_distance_ft, m.air_distance_ft, 1e-9);  // no flare, no wind: the same glide
  ASSERT_GT(f.nosedown_time_s, 0.3);
  EXPECT_LT(f.ground_distance_ft, m.ground_distance_ft - 1.0);
  // With delays past the nosedown the two rollouts are the same physics.
  LandingRules late = military;
  late.reverse_delay_s = 60.0;
  LandingRules late_far = late;
  late_far.standard = RuleSet::far_25;
  EXPECT_NEAR(solve(sample, late_far, Accuracy::converged).ground_distance_ft,
              solve(sample, late, Accuracy::converged).ground_distance_ft, 0.05);
}

TEST_F(Far25Landing_, TheFlareLengthensTheAirDistanceAndSoftensTheTouchdown) {
  const LandingResult plain = solve(sample, far);
  double previous_sink = plain.far25->touchdown_sink_rate_fps;
  EXPECT_NEAR(previous_sink, -plain.touchdown_sink_rate_fpm / 60.0, 1e-9);
  for (double rate_dps : {1.0, 2.0, 4.0}) {
    LandingRules r = far;
    r.flare = Flare{};
    r.flare->initiation_height_ft = 30.0;
    r.flare->pitch_rate_dps = rate_dps;
    const LandingResult l = solve(sample, r);
    const Far25Landing& f = *l.far25;
    EXPECT_TRUE(f.flare);
    EXPECT_GT(l.air_distance_ft, plain.air_distance_ft) << rate_dps;
    EXPECT_NEAR(l.air_distance_ft, f.glide_distance_ft + f.flare_distance_ft, 1e-9);
    EXPECT_LT(f.touchdown_sink_rate_fps, previous_sink) << rate_dps;
    previous_sink = f.touchdown_sink_rate_fps;
  }
  // A load factor increment is flown as the pitch rate dn g / V.
  LandingRules by_load = far;
  by_load.flare = Flare{};
  by_load.flare->initiation_height_ft = 30.0;
  by_load.flare->load_factor_increment = 0.1;
  LandingRules by_rate = by_load;
  by_rate.flare->load_factor_increment.reset();
  by_rate.flare->pitch_rate_dps = 0.1 * 32.174049 / (plain.approach_speed_kt * 1.688) * 57.2957795;
  EXPECT_NEAR(solve(sample, by_load).air_distance_ft, solve(sample, by_rate).air_distance_ft, 1e-6);
}

TEST_F(Far25Landing_, AFlareThatReachesItsSinkRateHoldsTheAttitude) {
  LandingRules r = far;
  r.flare = Flare{};
  r.flare->initiation_height_ft = 50.0;
  r.flare->pitch_rate_dps = 3.0;
  r.flare->touchdown_sink_rate_fps = 6.0;
  const LandingResult l = solve(sample, r);
  // Held at the attitude that gave 6 ft/s, the speed bleeds and the sink
  // creeps back up a little before touchdown.
  EXPECT_GT(l.far25->touchdown_sink_rate_fps, 5.0);
  EXPECT_LT(l.far25->touchdown_sink_rate_fps, 8.0);
  EXPECT_EQ(l.far25->glide_distance_ft, 0.0);  // the flare starts at the screen
}

TEST_F(Far25Landing_, FixedStepAndConvergedAgree) {
  LandingRules r = far;
  r.flare = Flare{};
  r.flare->pitch_rate_dps = 2.0;
  for (const LandingRules& rules : {far, r}) {
    const LandingResult a = solve(on(SurfaceCondition::wet), rules);
    const LandingResult b = solve(on(SurfaceCondition::wet), rules, Accuracy::converged);
    EXPECT_NEAR(a.total_distance_ft, b.total_distance_ft, 1.0);
    EXPECT_NEAR(a.far25->required_landing_distance_ft, b.far25->required_landing_distance_ft, 2.0);
  }
}

TEST_F(Far25Landing_, VrefAgainst123Vsr0AndTheWindHalved) {
  Conditions c = sample;
  c.headwind_kt = 20;
  const LandingResult l = solve(c, far);
  EXPECT_EQ(l.runway->headwind_used_kt, 10.0);  // 25.125(f)
  const SpeedMarginCheck& v = l.far25->vref;
  EXPECT_EQ(v.speed_kt, l.approach_speed_kt);
  EXPECT_EQ(v.stall_margin, 1.23);
  EXPECT_GT(v.reference_stall_speed_kt, l.stall_speed_kt);  // power off, against the 1973 power-on VS
  EXPECT_EQ(v.meets_stall_margin, v.speed_kt >= 1.23 * v.reference_stall_speed_kt);
  // The factored headwind shortens the landing by less than the whole one does.
  Conditions calm = sample;
  const double far_gain = solve(calm, far).total_distance_ft - l.total_distance_ft;
  const double military_gain = solve(calm, military).total_distance_ft - solve(c, military).total_distance_ft;
  EXPECT_GT(far_gain, 0.0);
  EXPECT_LT(far_gain, military_gain);
}

}  // namespace
