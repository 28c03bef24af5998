#include "milstol/atmosphere.hpp"

#include <cmath>
#include <span>
#include <string>

#include "milstol/constants.hpp"
#include "milstol/errors.hpp"

namespace milstol {
namespace {

// One KABD hyperbolic segment: T = k/(h - a) + b + d*h, valid up to h_max.
struct KabdFit {
  double k, a, b, d, h_max;
};

// MIL-STD-210A temperature fits (deg R against altitude in ft), ATMOS DATA.
constexpr KabdFit tropic_fits[] = {
    {-84270.12, 62808.804, 548.14631, -.0039108943, 53595.},
    {-215803.01, 94397.625, 233.43864, .0020330332, 69620.},
    {453.86956, 67598.227, 289.9406, 0.0013433339, 100000.},
};
constexpr KabdFit polar_fits[] = {
    {220.31153, -1058.4386, 443.77985, 0.0031011192, 3243.},
    {1623.9492, 15111.866, 455.6985, -5.1608824E-04, 9882.},
    {15029.377, 39599.146, 478.47166, -0.002800841, 30065.},
    {3663.7771, 13319.676, 400.08921, -2.5384826E-04, 86092.},
};
constexpr KabdFit hot_fits[] = {
    {-196560.19, 55620.773, 559.15407, -0.0039742099, 39400.},
    {-109942.52, 73731.986, 398.98426, 3.172946E-04, 50400.},
    {-123.23365, 47876.697, 410.41972, 1.8486342E-04, 66400.},
    {10388998., -63820.346, 260.37596, 0.0012429502, 100000.},
};
constexpr KabdFit cold_fits[] = {
    {-48393.349, 10737.404, 395.18101, 0.012984173, 3311.},
    {0.0, 1.0, 444.688, 0.0, 10744.},
    {627229540., 381783.16, 2121.0792, 0.0013101285, 30715.},
    {0.0, 1.0, 374.688, 0.0, 42377.},
    {-1609.4722, 51071.814, 597.11641, -0.0052531685, 50583.},
    {0.0, 1.0, 334.688, 0.0, 61087.},
    {-50710058., -31326.366, 1046.3219, -0.0026667396, 73055.},
};

// KABD: the first segment whose upper limit is not below h. Callers have
// checked the altitude, so a segment always exists.
double kabd(std::span<const KabdFit> fits, double h) {
  for (const KabdFit& f : fits) {
    if (h <= f.h_max) return f.k / (h - f.a) + f.b + f.d * h;
  }
  return fits.back().k / (h - fits.back().a) + fits.back().b + fits.back().d * h;
}

double standard_pressure_psf(double h) {
  if (h < 36089.239) return 2116.2218 * std::pow(1. - .68755856E-05 * h, 5.2558761);
  if (h < 65616.798) return 472.68164 * std::exp(1.7345725 - .48063428E-04 * h);
  return 114.3457 / std::pow(.9076852 + .14068774E-05 * h, 34.163194);
}

double standard_temperature_R(double h) {
  if (h < 36089.239) return 1.8 * (288.15 - .0019812 * h);
  if (h < 65616.798) return 389.97;
  return 1.8 * (196.65 + .0003048 * h);
}

double day_temperature_R(double h, const AtmosphereSpec& spec) {
  switch (spec.day) {
    case DayType::standard: return standard_temperature_R(h);
    case DayType::tropic: return kabd(tropic_fits, h);
    case DayType::polar: return h >= 86092. ? 378.27 : kabd(polar_fits, h);
    case DayType::hot: return kabd(hot_fits, h);
    case DayType::cold: return kabd(cold_fits, h);
    case DayType::user_temperature: return spec.temperature_F + constants::rankine_offset;
  }
  return standard_temperature_R(h);
}

}  // namespace

void check_altitude(double altitude_ft, const AtmosphereSpec& spec, const char* field) {
  if (!std::isfinite(altitude_ft)) throw InvalidInput(field, "must be a finite number");
  if (altitude_ft < min_altitude_ft || altitude_ft > max_altitude_ft)
    throw InvalidInput(field, "must be between -5000 and 100000 ft");
  if (spec.day == DayType::cold && altitude_ft > cold_day_max_altitude_ft)
    throw InvalidInput(field, "must be <= 73055 ft on a MIL-STD-210A cold day (the fits end there)");
}

AirState atmosphere(double h, const AtmosphereSpec& spec) {
  AirState air;
  air.pressure_psf = standard_pressure_psf(h);
  air.temperature_R = day_temperature_R(h, spec);
  air.density_ratio = .24509246 * air.pressure_psf / air.temperature_R;
  air.temperature_F = air.temperature_R - constants::rankine_offset;
  const double temperature_K = air.temperature_R / 1.8;
  air.speed_of_sound_fps = 65.770350 * std::sqrt(temperature_K);
  air.kinematic_viscosity_ft2s = .1281125E-04 * std::sqrt(temperature_K) /
                                 (air.density_ratio * (1. + 110.4 / temperature_K));
  return air;
}

}  // namespace milstol
