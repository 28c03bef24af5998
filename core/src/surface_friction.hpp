#pragma once
// The airplane braking coefficient on a reported surface: the explicit
// coefficient, an RCAM code or an RCR reading through the aircraft's table
// (or ours), FAR 25.109(c)'s wet-runway method, or the rules' 1973 value.
// docs/method.md, "Surface", gives the tables and their sources.
#include <optional>
#include <string>

#include "milstol/aircraft.hpp"
#include "milstol/runway.hpp"

namespace milstol::detail {

// A constant coefficient, or the wet-runway curve (which depends on the
// ground speed) capped at the dry coefficient.
struct Braking {
  double coefficient = 0.0;  // the constant, or the dry cap of the wet curve
  bool wet_curve = false;
  double tire_pressure_psi = 0.0;
  double antiskid_efficiency = 0.0;

  double at(double ground_speed_kt) const;
};

struct SurfaceBraking {
  Braking braking;
  double dry_coefficient = 0.0;  // the same runway dry (FAR 25.109(b)(1) compares with it)
  bool wet = false;    // not dry, for the rules
  std::string source;  // "rules", "explicit", "rcam 3", "rcr 12", "dry", "wet (FAR 25.109(c))"
};

SurfaceBraking surface_braking(const AircraftDefinition& aircraft, const std::optional<Surface>& surface,
                               double rules_braking_friction);

// FAR 25.109(c)(1): the maximum tire-to-ground wet runway braking
// coefficient at a ground speed (kt) and tire pressure (psi), the table's
// cubics in V/100 interpolated linearly in pressure (held below 50 psi).
double wet_runway_max_braking(double ground_speed_kt, double tire_pressure_psi);
// FAR 25.109(c)(2): the anti-skid efficiency of each system type.
double antiskid_efficiency(AntiskidSystem system);

void validate(const SurfaceFrictionData& data);

}  // namespace milstol::detail
