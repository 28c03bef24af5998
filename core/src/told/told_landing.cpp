#include "told/told_landing.hpp"

namespace milstol::detail {

ToldLanding landing_card(const LandingResult& r, const Conditions& conditions) {
  ToldLanding out;
  out.status = r.status;
  out.weight_lb = conditions.weight_lb;
  out.approach_speed = {r.approach_speed_kt, card_speed_kt(r.approach_speed_kt, CardRounding::up)};
  // The 1973 landing flies the approach speed onto the runway (no flare).
  out.touchdown_speed = {r.approach_speed_kt, card_speed_kt(r.approach_speed_kt, CardRounding::nearest)};
  out.air_distance = {r.air_distance_ft, card_distance_ft(r.air_distance_ft)};
  out.ground_distance = {r.ground_distance_ft, card_distance_ft(r.ground_distance_ft)};
  out.total_distance = {r.total_distance_ft, card_distance_ft(r.total_distance_ft)};
  const DeclaredDistances& d = conditions.runway->distances;
  out.against_declared_lda = d.landing_distance_available_ft.has_value();
  const double available_ft = d.landing_distance_available_ft.value_or(*d.takeoff_run_available_ft);
  out.total_check = {r.total_distance_ft, available_ft,
                     r.status == LandingStatus::ok && r.total_distance_ft <= available_ft};
  out.go_around_climb_rate_obstacle_fpm = r.climb_rate_available_obstacle_fpm;
  out.go_around_climb_rate_touchdown_fpm = r.climb_rate_available_touchdown_fpm;
  return out;
}

}  // namespace milstol::detail
