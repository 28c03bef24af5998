#pragma once
// The rule set a takeoff or landing is computed under, and the choices that
// only the civil rules use. milstol-1973 (the default) is the 1973 program's
// method; far-25 is 14 CFR Part 25's (docs/method.md, "Rule sets", cites the
// paragraph of every rule).
#include <optional>

namespace milstol {

enum class RuleSet {
  milstol_1973,  // balanced field to liftoff (takeoff), no-flare landing: AFFDL-TR-73-21
  far_25,        // 14 CFR 25.105-25.125 with the operating factors of 14 CFR 121.195
};

// Factors on the reported wind component along the runway. FAR 25.105(d)(1)
// and 25.125(f): not more than 50 % of a headwind, not less than 150 % of a
// tailwind. The 1973 set takes the reported wind (1 and 1) unless given.
struct WindFactors {
  double headwind = 1.0;
  double tailwind = 1.0;
  bool operator==(const WindFactors&) const = default;
};

// Which engine failure speed the far-25 takeoff is computed at.
enum class V1Choice {
  balanced,  // accelerate-stop distance = takeoff distance (or V1 at its bound)
  lowest,    // the lowest V1 at which the takeoff distance and run fit the declared distances
  highest,   // the highest at which the accelerate-stop distance fits
  given,     // V1Selection::speed_kt
};

struct V1Selection {
  V1Choice choice = V1Choice::balanced;
  double speed_kt = 0.0;  // with `given`
};

// How the far-25 rotation speed is set: a speed, or a ratio to the
// engine-out power-on stall speed or to VMCA. FAR 25.107(e) requires
// VR >= V1 and VR >= 1.05 VMCA: a VR below 1.05 VMCA is raised to it.
enum class RotationReference { speed, stall_speed, vmca };

struct RotationSpeed {
  RotationReference reference = RotationReference::speed;
  double value = 0.0;  // kt with `speed`, a ratio otherwise
};

// The far-25 landing flare: from the steady approach, at the initiation
// height the nose comes up at a pitch rate (or at the pitch rate that gives
// the normal load factor increment at the approach speed) until the sink rate
// is down to the touchdown sink rate, then the attitude is held to touchdown.
struct Flare {
  double initiation_height_ft = 20.0;
  std::optional<double> pitch_rate_dps = std::nullopt;           // one of these two
  std::optional<double> load_factor_increment = std::nullopt;
  double touchdown_sink_rate_fps = 3.0;
};

const char* to_string(RuleSet rules);
const char* to_string(V1Choice choice);

}  // namespace milstol
