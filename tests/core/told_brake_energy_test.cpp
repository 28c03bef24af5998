// The brake energy of an abort and the brake-energy speed VB: the
// quadrature in ground speed against the work of the brakes read from a
// time history, VB against the limit, and a limit below the energy at VMCG.
#include <gtest/gtest.h>

#include <cmath>

#include "environment.hpp"
#include "milstol/constants.hpp"
#include "milstol/reference_case.hpp"
#include "milstol/told.hpp"
#include "told/told_runs.hpp"
#include "told_sample.hpp"

using namespace milstol;

namespace {

constexpr int braked_wheels = 8;

using fixtures::sample_on_runway;

ToldRules takeoff_rules() {
  ToldRules r = fixtures::sample_told_rules();
  r.landing.reset();
  return r;
}

std::shared_ptr<const Aircraft> with_brake_limit(double per_brake_ft_lb) {
  AircraftDefinition d = reference::sample_aircraft();
  d.brakes_and_tires = BrakesAndTires{per_brake_ft_lb, braked_wheels, std::nullopt};
  return Aircraft::build(d);
}

// The work of the brakes' share of the friction, (mu_b - mu_roll) N, over
// the stop's recorded steps (trapezoids in distance), N = W - L - T sin(alpha_T)
// on the level runway. The row at the switch carries the forces from before
// it (no dumpers, idle): its interval takes the next row's force.
double brake_work_from_history(const std::vector<HistoryRow>& rows, double brakes_at_s, double mu_brake,
                               double mu_roll) {
  double work = 0, previous_force = -1, previous_ft = 0;
  for (const HistoryRow& r : rows) {
    if (r.segment != 24) continue;
    if (r.time_s <= brakes_at_s + 1e-9) {
      previous_ft = r.distance_ft;
      continue;
    }
    const double normal_lb =
        r.weight_lb - r.lift_lb - r.thrust_lb * std::sin(r.thrust_alpha_deg / constants::degrees_per_radian);
    const double force = (mu_brake - mu_roll) * std::max(0.0, normal_lb);
    work += 0.5 * (force + (previous_force < 0 ? force : previous_force)) * (r.distance_ft - previous_ft);
    previous_force = force;
    previous_ft = r.distance_ft;
  }
  return work;
}

TEST(BrakeEnergy, TheQuadratureIsTheWorkOfTheBrakesAlongTheStop) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const TakeoffRules rules = reference::sample_takeoff_rules();
  const Conditions c = sample_on_runway(2500.0);
  const detail::RunEnvironment env =
      detail::resolve_environment(*aircraft, c, RuleSet::milstol_1973, std::nullopt, rules.braking_friction);
  SolveOptions o;
  o.record_history = true;
  o.accuracy = {Accuracy::converged, 1e-11};
  for (double v_kt : {65.0, 84.0}) {
    detail::ToldRuns runs(*aircraft, env, rules, o);
    const std::optional<detail::Reach> at = runs.reach(v_kt * constants::fps_per_knot);
    const std::optional<detail::Abort> stop = runs.abort_from(v_kt * constants::fps_per_knot);
    ASSERT_TRUE(at && stop);
    const double brakes_at_s = at->time_s + rules.reaction_time_s + rules.braking_delay_s;
    const double from_history =
        brake_work_from_history(runs.result().history, brakes_at_s, rules.braking_friction, rules.rolling_friction);
    // Measured: within 3e-5 at 65 and at 84 kt.
    EXPECT_NEAR(stop->brake_energy_ft_lb / from_history, 1.0, 1e-4) << v_kt;
    // Less than the kinetic energy at the abort speed: drag, reverse and
    // the rolling friction take the rest.
    const double mass_slug = c.weight_lb / constants::gravity_fps2;
    const double kinetic_ft_lb = 0.5 * mass_slug * std::pow(v_kt * constants::fps_per_knot, 2);
    EXPECT_LT(stop->brake_energy_ft_lb, 0.6 * kinetic_ft_lb) << v_kt;
    EXPECT_GT(stop->brake_energy_ft_lb, 0.2 * kinetic_ft_lb) << v_kt;
  }
}

TEST(BrakeEnergy, RaisingTheLimitNeverLowersTheSpeed) {
  double previous_kt = 0;
  for (double limit : {0.5e6, 1.0e6, 1.5e6, 2.0e6, 2.4e6, 3.0e6}) {
    const ToldCard k = solve_told(*with_brake_limit(limit), sample_on_runway(2500.0), takeoff_rules());
    const BrakeEnergySpeed& b = k.takeoff.brake_energy;
    ASSERT_NE(b.status, BrakeEnergyStatus::not_given) << limit;
    EXPECT_GE(b.speed.kt, previous_kt) << limit;
    EXPECT_EQ(b.braked_wheels, braked_wheels);
    if (b.status == BrakeEnergyStatus::found) {
      EXPECT_GT(b.speed.kt, previous_kt + 1.0) << limit;
      EXPECT_NEAR(b.energy_per_brake_ft_lb / limit, 1.0, 1e-6) << limit;
    } else {
      EXPECT_EQ(b.status, BrakeEnergyStatus::above_liftoff_speed);
      EXPECT_EQ(b.speed.kt, k.takeoff.liftoff_speed.kt);
      EXPECT_LE(b.energy_per_brake_ft_lb, limit);
    }
    previous_kt = b.speed.kt;
  }
  // Measured: 2.0e6 ft-lb per brake gives VB 81.17 kt, below the refusal speed, so it sets S1.
  const ToldCard k = solve_told(*with_brake_limit(2.0e6), sample_on_runway(2500.0), takeoff_rules());
  EXPECT_NEAR(k.takeoff.brake_energy.speed.kt, 81.17, 0.01);
  EXPECT_EQ(k.takeoff.decision.upper_set_by, UpperBound::brake_energy_speed);
  EXPECT_EQ(k.takeoff.decision.s1.kt, k.takeoff.brake_energy.speed.kt);
  EXPECT_EQ(k.takeoff.decision.s1.card_kt, 81.0);
}

TEST(BrakeEnergy, ALimitBelowTheEnergyAtVmcgLeavesNoDecisionSpeed) {
  const ToldCard generous = solve_told(*with_brake_limit(5e6), sample_on_runway(2500.0), takeoff_rules());
  const double at_vmcg = generous.takeoff.brake_energy.energy_at_vmcg_per_brake_ft_lb;
  EXPECT_NEAR(at_vmcg, 1.377e6, 1e3);
  const ToldCard k = solve_told(*with_brake_limit(0.95 * at_vmcg), sample_on_runway(2500.0), takeoff_rules());
  EXPECT_EQ(k.status, ToldStatus::no_decision_speed);
  const DecisionSpeed& d = k.takeoff.decision;
  EXPECT_EQ(d.status, DecisionStatus::none);
  EXPECT_EQ(d.upper_set_by, UpperBound::brake_energy_speed);
  EXPECT_LT(k.takeoff.brake_energy.speed.kt, k.takeoff.vmcg.kt);
  EXPECT_DOUBLE_EQ(d.shortfall_kt, d.lower.kt - k.takeoff.brake_energy.speed.kt);
  // Just above it, the energy speed is above VMCG (and below the minimum go speed here).
  const ToldCard above = solve_told(*with_brake_limit(1.05 * at_vmcg), sample_on_runway(2500.0), takeoff_rules());
  EXPECT_GT(above.takeoff.brake_energy.speed.kt, above.takeoff.vmcg.kt);
}

TEST(BrakeEnergy, WithoutTheAircraftsLimitThereIsNoBrakeEnergySpeed) {
  const auto aircraft = Aircraft::build(reference::sample_aircraft());
  const ToldCard k = solve_told(*aircraft, sample_on_runway(2500.0), takeoff_rules());
  EXPECT_EQ(k.takeoff.brake_energy.status, BrakeEnergyStatus::not_given);
  EXPECT_NE(k.takeoff.decision.upper_set_by, UpperBound::brake_energy_speed);
}

}  // namespace
