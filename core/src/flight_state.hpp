#pragma once
// The state one run carries, in place of the 1973 program's COMMON blocks and
// the static locals that survived between calls. Each run owns one; nothing
// here is shared between runs. The listing's names are given beside ours.
#include <limits>

#include "aero_rows.hpp"
#include "kept_sincos.hpp"
#include "milstol/aircraft.hpp"
#include "milstol/atmosphere.hpp"
#include "milstol/solver.hpp"
#include "milstol/tables.hpp"
#include "surface_friction.hpp"

namespace milstol::detail {

// The numerical settings of a run: the listing's, or tightened for the
// converged-accuracy mode (docs/method.md, "Converged accuracy").
struct Numerics {
  bool converged = false;
  double tolerance = 0;                // converged: relative local error per step
  double trim_tolerance_scale = 1.0;   // times AEQFM's 0.0002 g
  double stall_speed_tolerance = 1e-4;  // TAKEOFF/LANDING's YVTF test
  int min_stall_steps = 0;             // at least this many Mach iterations allowed
  double balance_tolerance_ft = 2.0;
  int max_balance_iterations = 20;

  static Numerics for_accuracy(const AccuracyOptions& accuracy);
};

// Everything about the aircraft and the phase that stays fixed during a run.
struct Model {
  const Aircraft& aircraft;
  Configuration configuration;
  double wing_area_ft2;             // S
  double wing_incidence_rad;        // WINCR
  double thrust_incidence_rad;      // THIR
  double stall_alpha_deg;           // ACLMD
  double stall_alpha_rad;           // ALPHD
  double max_alpha_rad;             // ALMXR
  double ground_contact_alpha_rad;  // GALMXR
  double flat_plate_cd;             // CDBP = FBP/S
  double quarter_chord_height_ft;   // C4HT
  double flap_deg;                  // DFLP
  Stencil flap_stencil;             // LOOK's flap-axis points for DFLP
  AtmosphereSpec atmosphere;        // IATM, TEMF
  Numerics numerics;
  // The runway (ours): its slope, and the braking coefficient on its surface
  // (BCOEF on a runway without a surface report).
  bool sloped = false;
  double slope_rad = 0, slope_sin = 0, slope_cos = 1;
  Braking braking;

  Model(const Aircraft& a, const AlphaLimits& limits, double flap, const AtmosphereSpec& atm);
  void set_runway(double slope_angle_rad, const Braking& runway_braking);
};

// Gill's storage registers, one per integrated variable (GINTG's locals).
struct GillRegisters {
  double distance = 0, airspeed = 0, height = 0, climb_rate = 0, theta = 0;  // QXE QXE2 QZE QZE2 QTH
};

enum class EomMode {  // AEQFM's INDEX
  ground = 1,                // accelerations given alpha, gamma and friction
  given_alpha_gamma = 2,     // accelerations given alpha, gamma
  solve_alpha_gamma = 3,     // alpha and gamma for given GN, GT
  solve_alpha_normal = 4,    // alpha and AN for given gamma, GT
  solve_alpha_tangential = 5,  // alpha and AT for given gamma, GN
  solve_alpha_throttle = 6,  // alpha and throttle for given gamma, GN, GT
};

enum class Integrate { speed_distance = 1, with_attitude = 2, with_height = 3 };  // INT

struct FlightState {
  // LIST2
  double alpha_rad = 0;        // ALFAR
  double throttle = 0;         // THRTL
  double gamma_rad = 0;        // GAMR
  double airspeed_fps = 0;     // VTF (true airspeed)
  double weight_lb = 0;        // WT
  double altitude_ft = 0;      // HF
  double time_s = 0;           // TIMS
  double headwind_fps = 0;     // VWF (true)
  double lift_lb = 0;          // LIFT
  double drag_lb = 0;          // DRAG
  double thrust_per_engine_lb = 0;  // THRST
  double engines_operating = 0;     // ENGNO
  // LIST3
  double cl = 0, cd = 0;       // CL, CD
  double qs_lb = 0;            // QS, dynamic pressure times wing area
  double thrust_alpha_rad = 0;  // ALTHR
  double clmax = 0;            // CLMAX
  double pitch_rate_rps = 0;   // Q
  double stall_speed_fps = 0;  // VSF
  // LIST4
  double gross_thrust_lb = 0;  // TGROS, all engines along the thrust axis
  double ram_drag_lb = 0;      // DWA
  double slot_thrust_lb = 0;   // THMOM
  // LIST5, cached per altitude
  AirState air;
  double air_altitude_ft = std::numeric_limits<double>::quiet_NaN();
  KeptAeroRows aero_rows;      // AERO2's lookup, kept while alpha stays put
  KeptSinCos thrust_alpha_trig, gamma_trig;  // of ALTHR and GAMR
  // LIST8
  double friction = 0;         // COEF
  double gn = 1, gt = 0;       // GN, GT load factors the trims aim at
  double an_fps2 = 0, at_fps2 = 0, ax_fps2 = 0, az_fps2 = 0;  // AN AT AXE AZE
  double excess_lift_lb = 0;   // FLIFT
  // LIST15, LGEOM
  Integrate integrate = Integrate::speed_distance;  // INT
  double xe_dot = 0, ze_dot = 0, xe_ft = 0, ze_ft = 0;  // XEDOT ZEDOT XE ZE
  int gill_pass = 1;           // ILOOP
  double step_s = 0;           // DTIME
  double theta_rad = 0;        // THETR
  // CONTROL
  bool reverse_on = false;     // IREV
  bool dumpers_on = false;     // ISP
  int engine_mode = 1;         // NENG: 0 all engines, 1 reversing, 2 one engine out
  bool wet_braking = false;    // ours: the braking coefficient follows Model::braking's wet curve
  // static locals of the listing
  bool clmax_first_call_done = false;  // AERO1's II
  GillRegisters gill;
  int trim_failures = 0;       // IERR = 3 events
  bool trim_singular = false;
  // What the run has cost: evaluations of the forces and accelerations
  // (AEQFM's labels 120-180), each trim iteration and integration pass one.
  int equation_evaluations = 0;
};

// ATMOS at `altitude_ft`, evaluated only when the altitude changes.
void set_altitude(const Model& m, FlightState& s, double altitude_ft);
// RHOS: half the density times the wing area.
double half_rho_s(const Model& m, const FlightState& s);

}  // namespace milstol::detail
