#pragma once
// Physical constants and unit conversions exactly as the 1973 listing's DATA
// statement in PROGRAM MILSTOL gives them (LIST6). The knot is 1.688 ft/s there,
// not 1.68781: results reproduce the report only with the listing's values.

namespace milstol::constants {

inline constexpr double degrees_per_radian = 57.2957795;              // RTOD
inline constexpr double radians_per_degree = 1.0 / degrees_per_radian; // DTOR
inline constexpr double fps_per_knot = 1.688;                          // KTOF
inline constexpr double knots_per_fps = 1.0 / fps_per_knot;            // FTOK
inline constexpr double gravity_fps2 = 32.174049;                      // GZ
inline constexpr double sea_level_density_slug_ft3 = 0.0023768924;     // RHOZ
inline constexpr double half_sea_level_density = 0.0011884462;         // RHOZ2
inline constexpr double sea_level_pressure_psf = 2116.2218;            // PZ
inline constexpr double rankine_offset = 459.67;

}  // namespace milstol::constants
