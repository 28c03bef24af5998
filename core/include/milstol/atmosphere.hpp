#pragma once
// ATMOS: 1962 US Standard Atmosphere pressure altitude with the standard day
// or a MIL-STD-210A tropic, polar, hot or cold day temperature, or a user
// temperature. Pure function of altitude and day.

namespace milstol {

enum class DayType { standard, tropic, polar, hot, cold, user_temperature };

struct AtmosphereSpec {
  DayType day = DayType::standard;
  double temperature_F = 59.0;  // only for DayType::user_temperature (TEMF)
};

struct AirState {
  double pressure_psf = 0;            // PAMB
  double temperature_R = 0;           // TEMR
  double temperature_F = 0;           // TEMF
  double density_ratio = 0;           // SIG
  double speed_of_sound_fps = 0;      // SOUND
  double kinematic_viscosity_ft2s = 0;  // NU
};

// Altitudes the listing's fits cover: -5,000 ft up to 100,000 ft (the cold
// day's last fit ends at 73,055 ft). Outside them InvalidInput is thrown; the
// 1973 program printed "UPPER LIMIT OF X EXCEEDED" and went on with a stale
// temperature.
inline constexpr double min_altitude_ft = -5000.0;
inline constexpr double max_altitude_ft = 100000.0;
inline constexpr double cold_day_max_altitude_ft = 73055.0;

AirState atmosphere(double altitude_ft, const AtmosphereSpec& spec);

// Throws InvalidInput when `altitude_ft` is outside what `spec` covers.
void check_altitude(double altitude_ft, const AtmosphereSpec& spec, const char* field);

}  // namespace milstol
