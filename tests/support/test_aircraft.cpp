#include "test_aircraft.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace milstol::fixtures {
namespace {

using Coefficient = std::function<double(double alpha_deg, double ct, double flap_deg)>;

AeroTableData tabulate(const Coefficient& cl, const Coefficient& cd) {
  AeroTableData t;
  t.alpha_deg = {-4, 0, 4, 8, 12, 16, 20, 24, 28, 32};
  t.thrust_coefficient = {0, 1, 3, 5};
  t.flap_deg = {0, 20, 40, 60};
  for (double z : t.flap_deg)
    for (double c : t.thrust_coefficient)
      for (double a : t.alpha_deg) {
        t.lift_coefficient.push_back(cl(a, c, z));
        t.drag_coefficient.push_back(cd(a, c, z));
      }
  return t;
}

PropulsionData turbofans(double static_thrust_lb) {
  PropulsionData p;
  p.engine_count = 4;
  p.scale = 1;
  p.airspeed_kt = {0, 20, 40, 60, 80, 100, 120, 140, 160, 180, 200};
  for (double v : p.airspeed_kt) {
    p.max_gross_thrust_lb.push_back(static_thrust_lb * (1.0 + 0.0008 * v));
    p.ram_drag_lb.push_back(0.25 * static_thrust_lb * v / 120.0);
    p.idle_gross_thrust_lb.push_back(0.04 * static_thrust_lb - 3.0 * v);
    p.reverse_thrust_lb.push_back(-0.4 * static_thrust_lb * std::min(1.0, v / 40.0));
  }
  return p;
}

// Lift that stalls gently past 24 deg.
double stalling(double alpha_deg, double slope_per_deg) {
  const double a = std::min(alpha_deg, 24.0);
  return slope_per_deg * a - 0.004 * std::max(0.0, alpha_deg - 24.0) * 10.0;
}

}  // namespace

AircraftDefinition mechanical_flap_aircraft() {
  AircraftDefinition a;
  a.name = "test: mechanical flaps, vectored thrust";
  a.configuration = Configuration::mechanical_flap_vectored_thrust;
  a.wing_area_ft2 = 1800;
  a.wing_incidence_deg = 2;
  a.flat_plate_drag_area_ft2 = 10;
  a.lift_dumpers = {-1.2, 0.2};
  a.engine_out_controls = {-0.2, 0.04};
  a.takeoff_limits = {22, 18, 16};
  a.landing_limits = {22, 16, 16};
  a.aero_tables = tabulate(
      [](double al, double ct, double fl) { return 0.3 + 0.025 * fl + stalling(al, 0.09) + 0.15 * ct; },
      [](double al, double ct, double fl) {
        const double cl = 0.3 + 0.025 * fl + stalling(al, 0.09) + 0.15 * ct;
        return 0.04 + 0.003 * fl + 0.05 * cl * cl;
      });
  a.propulsion = turbofans(15000);
  a.propulsion.thrust_incidence_deg = 30;
  return a;
}

AircraftDefinition internally_blown_aircraft() {
  AircraftDefinition a;
  a.name = "test: internally blown flaps";
  a.configuration = Configuration::internally_blown_flap;
  a.wing_area_ft2 = 1500;
  a.lift_dumpers = {-1.5, 0.25};
  a.engine_out_controls = {-0.3, 0.05};
  a.takeoff_limits = {24, 20, 18};
  a.landing_limits = {22, 18, 18};
  // Blowing momentum coefficient raises lift strongly (supercirculation).
  a.aero_tables = tabulate(
      [](double al, double ct, double fl) { return 0.4 + 0.03 * fl + stalling(al, 0.10) + 0.9 * std::sqrt(ct) * (0.5 + fl / 60.0); },
      [](double al, double ct, double fl) {
        const double cl = 0.4 + 0.03 * fl + stalling(al, 0.10);
        return 0.05 + 0.004 * fl + 0.06 * cl * cl - 0.3 * ct;
      });
  a.propulsion = turbofans(14000);
  for (double v : a.propulsion.airspeed_kt) a.propulsion.slot_thrust_lb.push_back(2500.0 + 2.0 * v);
  return a;
}

AircraftDefinition linear_lift_aircraft() {
  AircraftDefinition a = mechanical_flap_aircraft();
  a.name = "test: linear lift";
  a.wing_incidence_deg = 0;
  a.flat_plate_drag_area_ft2 = 0;
  a.aero_tables = tabulate([](double al, double, double) { return 0.2 + 0.1 * al; },
                           [](double, double, double) { return 0.1; });
  a.propulsion.thrust_incidence_deg = 0;
  return a;
}

TakeoffRules test_takeoff_rules() {
  TakeoffRules r;
  r.flap_deg = 20;
  r.vmcg_kt = 70;
  r.vmca_kt = 80;
  return r;
}

LandingRules test_landing_rules() {
  LandingRules r;
  r.flap_deg = 40;
  r.max_sink_rate_fps = 12;
  r.vmca_kt = 70;
  return r;
}

}  // namespace milstol::fixtures
