#include "surface_friction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "milstol/errors.hpp"
#include "milstol/input_fields.hpp"
#include "validation.hpp"

namespace milstol::detail {
namespace {

// FAR 25.109(c)(1), the table of mu_t/g_MAX: per tire pressure, the
// coefficients of (V/100)^3, (V/100)^2, V/100 and 1, V the ground speed in knots.
struct WetLine {
  double pressure_psi;
  std::array<double, 4> c;
};
constexpr std::array<WetLine, 4> wet_lines = {{
    {50.0, {-0.0350, 0.306, -0.851, 0.883}},
    {100.0, {-0.0437, 0.320, -0.805, 0.804}},
    {200.0, {-0.0331, 0.252, -0.658, 0.692}},
    {300.0, {-0.0401, 0.263, -0.611, 0.614}},
}};
constexpr double max_table_pressure_psi = 300.0;

// Our defaults when the aircraft gives no table (docs/method.md, "Surface").
// RCAM codes 1..5: airplane braking coefficients as we read AC 25-32's table
// (poor 0.04 ... good 0.20); code 6 is dry.
constexpr std::array<double, 5> default_rcam_braking = {0.04, 0.08, 0.12, 0.16, 0.20};
// An RCR is a decelerometer reading in ft/s^2, 23 on a dry runway: the dry
// coefficient scaled by RCR / 23.
constexpr double dry_rcr = 23.0;

double cubic(const WetLine& line, double x) { return ((line.c[0] * x + line.c[1]) * x + line.c[2]) * x + line.c[3]; }

double rcr_braking(const SurfaceFrictionData* data, int rcr, double dry) {
  if (!data || data->rcr.empty()) return dry * std::min(1.0, rcr / dry_rcr);
  const std::vector<double>& x = data->rcr;
  const std::vector<double>& y = data->rcr_braking_friction;
  if (rcr <= x.front()) return y.front();
  if (rcr >= x.back()) return y.back();
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), double(rcr)) - x.begin());
  const double f = (rcr - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

double rcam_braking(const SurfaceFrictionData* data, int code) {
  const size_t i = static_cast<size_t>(code - 1);
  if (data && !data->rcam_braking_friction.empty()) return data->rcam_braking_friction[i];
  return default_rcam_braking[i];
}

}  // namespace

double wet_runway_max_braking(double ground_speed_kt, double tire_pressure_psi) {
  const double x = std::max(0.0, ground_speed_kt) / 100.0;
  const double p = std::clamp(tire_pressure_psi, wet_lines.front().pressure_psi, max_table_pressure_psi);
  size_t i = 1;
  while (i + 1 < wet_lines.size() && p > wet_lines[i].pressure_psi) ++i;
  const WetLine& lo = wet_lines[i - 1];
  const WetLine& hi = wet_lines[i];
  const double f = (p - lo.pressure_psi) / (hi.pressure_psi - lo.pressure_psi);
  return cubic(lo, x) + f * (cubic(hi, x) - cubic(lo, x));
}

double antiskid_efficiency(AntiskidSystem system) {
  switch (system) {
    case AntiskidSystem::on_off: return 0.30;
    case AntiskidSystem::quasi_modulating: return 0.50;
    case AntiskidSystem::fully_modulating: return 0.80;
  }
  return 0.30;
}

double Braking::at(double ground_speed_kt) const {
  if (!wet_curve) return coefficient;
  return std::min(coefficient, antiskid_efficiency * wet_runway_max_braking(ground_speed_kt, tire_pressure_psi));
}

SurfaceBraking surface_braking(const AircraftDefinition& aircraft, const std::optional<Surface>& surface,
                               double rules_braking_friction) {
  SurfaceBraking out;
  out.braking.coefficient = out.dry_coefficient = rules_braking_friction;
  out.source = "rules";
  if (!surface) return out;
  const SurfaceFrictionData* data = aircraft.surface_friction ? &*aircraft.surface_friction : nullptr;
  const double dry = data && data->dry_braking_friction ? *data->dry_braking_friction : rules_braking_friction;
  out.dry_coefficient = dry;
  const Surface& s = *surface;
  if (s.condition) out.wet = *s.condition == SurfaceCondition::wet;
  else if (s.rcam) out.wet = *s.rcam < 6;
  else if (s.rcr) out.wet = *s.rcr < dry_rcr;

  if (s.braking_friction) {
    out.braking.coefficient = *s.braking_friction;
    out.source = "explicit";
  } else if (s.rcam) {
    out.braking.coefficient = *s.rcam == 6 ? dry : std::min(dry, rcam_braking(data, *s.rcam));
    out.source = "rcam " + std::to_string(*s.rcam);
  } else if (s.rcr) {
    out.braking.coefficient = std::min(dry, rcr_braking(data, *s.rcr, dry));
    out.source = "rcr " + std::to_string(*s.rcr);
  } else if (s.condition == SurfaceCondition::wet) {
    out.braking = {dry, true, data ? data->max_tire_pressure_psi : SurfaceFrictionData{}.max_tire_pressure_psi,
                   data && data->antiskid_efficiency ? *data->antiskid_efficiency
                                                     : antiskid_efficiency(data ? data->antiskid
                                                                                : SurfaceFrictionData{}.antiskid)};
    out.source = "wet (FAR 25.109(c))";
  } else if (s.condition == SurfaceCondition::dry) {
    out.braking.coefficient = dry;
    out.source = "dry";
  }
  return out;
}

void validate(const SurfaceFrictionData& d) {
  input::check_fields(d, input::surface_friction_fields(), "surface_friction/");
  if (!d.rcr.empty() || !d.rcr_braking_friction.empty()) {
    check_breakpoints(d.rcr, 1, "surface_friction/rcr");
    for (size_t i = 0; i < d.rcr.size(); ++i)
      check::within(d.rcr[i], 1.0, 26.0, "surface_friction/rcr/" + std::to_string(i));
    check_values(d.rcr_braking_friction, d.rcr.size(), "surface_friction/rcr_braking_friction");
    for (size_t i = 0; i < d.rcr_braking_friction.size(); ++i)
      check::within(d.rcr_braking_friction[i], 0.0, 1.0, "surface_friction/rcr_braking_friction/" + std::to_string(i));
  }
  if (!d.rcam_braking_friction.empty()) {
    check_values(d.rcam_braking_friction, 5, "surface_friction/rcam_braking_friction");
    for (size_t i = 0; i < 5; ++i)
      check::within(d.rcam_braking_friction[i], 0.0, 1.0, "surface_friction/rcam_braking_friction/" + std::to_string(i));
  }
  if (!*input::choice_name(input::antiskid_field().choices, d.antiskid))
    throw InvalidInput("surface_friction/antiskid", "must be on_off, quasi_modulating or fully_modulating");
}

}  // namespace milstol::detail
