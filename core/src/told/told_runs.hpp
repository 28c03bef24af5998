#pragma once
// The runs a TOLD card is made of, each from brake release on the card's
// runway, built from the takeoff pieces: all engines to a speed; the abort
// from a speed (the critical engine failing there, then the rules' abort
// procedure to rest) with the energy its brakes absorb; the go from a
// speed (engine out to VR, the rotation, liftoff, the climb to a screen);
// the all-engines takeoff. docs/method.md, "TOLD".
#include <optional>

#include "takeoff_segments.hpp"

namespace milstol::detail {

struct Reach {
  double distance_ft = 0, time_s = 0;  // from brake release
};

struct Abort {
  double distance_ft = 0;       // brake release to rest
  double stop_time_s = 0;       // from the abort speed to rest
  double brake_energy_ft_lb = 0;  // all brakes together
};

class ToldRuns : TakeoffSegments {
 public:
  ToldRuns(const Aircraft& aircraft, const RunEnvironment& env, const TakeoffRules& rules,
           const SolveOptions& options);

  // Each returns nothing when its run failed (failed() then holds, and the
  // result's status and warnings say why); a failure ends every later run.
  std::optional<Reach> reach(double airspeed_fps);
  std::optional<Abort> abort_from(double airspeed_fps);
  // To liftoff, and on to `screen_ft` when given (the path says whether the
  // climb got there).
  std::optional<TakeoffPath> go_from(double airspeed_fps, double vr_fps, std::optional<double> screen_ft);
  std::optional<TakeoffPath> all_engines(double vr_fps, double screen_ft);

  // The airspeed at brake release (the headwind, true; not below 0).
  double start_airspeed_fps() const;
  double headwind_fps() const { return s_.headwind_fps; }
  bool failed() const { return failed_; }
  // The status, warnings and cost of the runs so far.
  const TakeoffResult& result() { return finished(); }
};

}  // namespace milstol::detail
