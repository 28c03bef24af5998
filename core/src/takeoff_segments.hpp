#pragma once
// The takeoff's pieces beyond the 1973 program, each callable on its own on
// the current state of a run: accelerate along the runway to a speed, stop
// with an abort procedure, rotate from VR to liftoff, climb to the screen.
// Distances and times run on from where the state is (brake release, for a
// path started with start_from_rest). docs/method.md, "Past liftoff".
#include <vector>

#include "phase_run.hpp"

namespace milstol::detail {

enum class Engines { all, one_out };

// How a takeoff is stopped: thrust held at its setting for the reaction
// time, then idle; after the braking delay, brakes, lift dumpers and, when
// credited, reverse thrust.
struct StopProcedure {
  double reaction_time_s = 1.0;
  double braking_delay_s = 2.0;  // after the reaction time
  bool reverse_thrust = true;
};

// History segment numbers of these pieces (the listing's run from 1 to 11).
namespace segment {
inline constexpr int ground_run = 20;      // all engines, from rest
inline constexpr int engine_out_run = 21;  // V1 to VR, engine out
inline constexpr int rotation = 22;        // VR to liftoff
inline constexpr int climb = 23;           // liftoff to the screen
inline constexpr int stop = 24;            // V1 to rest
}  // namespace segment

class TakeoffSegments : protected PhaseRun<TakeoffResult, TakeoffStatus> {
 protected:
  TakeoffSegments(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
                  const SolveOptions& options);

  void at_runway() { set_altitude(model_, s_, runway_ft_ + model_.quarter_chord_height_ft); }
  void set_engines(Engines engines);
  // A new segment integrating `variables` at `step_s` (faithful mode).
  void begin(Integrate variables, double step_s);
  // At rest at the start of the runway with the brakes released: full
  // thrust, rolling friction, zero attitude.
  void start_from_rest(Engines engines);
  // Full thrust along the runway to `airspeed_fps`.
  bool accelerate_to(double airspeed_fps, int segment_number);
  // From the current speed to rest; `at_brakes`, when given, receives the
  // state as the brakes come on (left alone if the aircraft stops before).
  bool stop(const StopProcedure& procedure, FlightState* at_brakes = nullptr);
  // From VR: the nose comes up at the rotation rate, held at the
  // ground-contact attitude, until the normal load on the wheels vanishes.
  bool rotate_to_liftoff();
  // The attitude (above the runway) the pitch law holds after liftoff: the
  // rules' climb attitude, or the steady climb attitude at the current speed
  // with the current engines; never below the current attitude, nor above
  // the one that puts alpha at its maximum on the runway's path.
  double climb_attitude_rad();
  // The steady climb (a_n = a_t = 0, AEQFM mode 3) at `airspeed_fps` with
  // the state's engines and throttle, in the air at the runway's altitude:
  // a copy of the state, trimmed (check its trim_singular).
  FlightState steady_climb(double airspeed_fps) const;
  // From liftoff: the rotation rate up to `attitude_rad`, then held, to
  // each height in turn (ascending); one crossing per height.
  bool climb_to(const std::vector<double>& heights_ft, double attitude_rad, std::vector<ScreenPoint>& crossings);
  // From liftoff, the rest of `path`: the climb to `screen_ft`, and to 35 ft
  // as well when the screen is lower and `with_35_ft`.
  bool climb_path(double screen_ft, bool with_35_ft, TakeoffPath& path);
  // A path from rest with all engines: VR, rotation, climb.
  bool all_engines_path(double vr_fps, double screen_ft, TakeoffPath& path);

  ScreenPoint point_here() const;
  double ground_speed_fps() const { return s_.xe_dot - s_.headwind_fps; }

  const TakeoffRules& rules_;
  Engines engines_ = Engines::all;
};

}  // namespace milstol::detail
