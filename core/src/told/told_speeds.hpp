#pragma once
// The TOLD card's speed searches on its runs: the refusal speed, the
// minimum go speed and the brake-energy speed (docs/method.md, "TOLD").
#include <optional>

#include "milstol/told.hpp"
#include "told/told_runs.hpp"

namespace milstol::detail {

// The highest speed, up to `vlof_fps`, from which the abort stops within `asda_ft`.
RefusalSpeed refusal_speed(ToldRuns& runs, double asda_ft, double vlof_fps);

// The lowest engine failure speed, up to `vr_fps`, from which the go ends
// within `available_ft`: at liftoff, or at `screen_ft` when given.
MinimumGoSpeed minimum_go_speed(ToldRuns& runs, double available_ft, double vr_fps, std::optional<double> screen_ft);

// The highest abort speed, up to `vlof_fps`, whose energy per brake, the
// brakes' energy shared among `braked_wheels`, is within `limit_ft_lb`.
BrakeEnergySpeed brake_energy_speed(ToldRuns& runs, double limit_ft_lb, int braked_wheels, double vlof_fps,
                                    double vmcg_fps);

}  // namespace milstol::detail
