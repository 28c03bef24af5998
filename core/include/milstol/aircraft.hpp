#pragma once
// The aircraft as a client defines it (AircraftDefinition: plain data, the
// report's namelists AERT1 and THT1) and as the solver uses it (Aircraft:
// validated once, tables built, shared read-only between runs).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "milstol/tables.hpp"

namespace milstol {

enum class Configuration {  // JFIG
  mechanical_flap_vectored_thrust = 1,
  externally_blown_flap = 2,
  internally_blown_flap = 3,
};

enum class ReverseMode {  // NENG as read from THT1
  none = 0,
  all_engines = 1,
  engine_out_symmetric = 2,
};

// Angle-of-attack limits, which the report's sample gives anew for the
// landing flap (second AERT1): ACLMD, ALPMX, GALMX.
struct AlphaLimits {
  double stall_alpha_deg = 0.0;           // ACLMD
  double max_alpha_deg = 0.0;             // ALPMX
  double ground_contact_alpha_deg = 0.0;  // GALMX
  bool operator==(const AlphaLimits&) const = default;
};

struct CoefficientIncrement {
  double delta_cl = 0.0;
  double delta_cd = 0.0;
  bool operator==(const CoefficientIncrement&) const = default;
};

struct AeroTableData {
  std::vector<double> alpha_deg;           // XC
  std::vector<double> thrust_coefficient;  // YC
  std::vector<double> flap_deg;            // ZC
  std::vector<double> lift_coefficient;    // CLA, alpha fastest, then CT, then flap
  std::vector<double> drag_coefficient;    // CDA
  bool operator==(const AeroTableData&) const = default;
};

// Per-engine tables against true airspeed. Empty optional tables are zero.
struct PropulsionData {
  double engine_count = 4.0;          // ENGNO
  double scale = 1.0;                 // SCALE
  double thrust_incidence_deg = 0.0;  // THID
  ReverseMode reverse_mode = ReverseMode::all_engines;  // NENG (see docs/method.md)
  std::vector<double> airspeed_kt;           // VKS
  std::vector<double> max_gross_thrust_lb;   // THST
  std::vector<double> ram_drag_lb;           // RDRG
  std::vector<double> idle_gross_thrust_lb;  // TIDL
  std::vector<double> slot_thrust_lb;        // TSLT (optional)
  std::vector<double> reverse_thrust_lb;     // TREV (optional, negative)
  std::vector<double> windmill_drag_lb;      // DWME (optional)
  bool operator==(const PropulsionData&) const = default;
};

// FAR 25.109(c)(2)'s anti-skid system types.
enum class AntiskidSystem { on_off, quasi_modulating, fully_modulating };

// The airplane braking coefficient on reported surfaces, for this aircraft.
// Absent (or an empty table within it): the defaults of docs/method.md,
// "Surface". Every coefficient is capped at the dry one.
struct SurfaceFrictionData {
  std::optional<double> dry_braking_friction = std::nullopt;  // default: the rules' braking_friction
  std::vector<double> rcr;                   // runway condition readings, increasing
  std::vector<double> rcr_braking_friction;  // the coefficient at each (linear between, held beyond)
  std::vector<double> rcam_braking_friction;  // 5 values, runway condition codes 1 to 5 (6 is dry)
  double max_tire_pressure_psi = 200.0;       // FAR 25.109(c)(1)
  AntiskidSystem antiskid = AntiskidSystem::fully_modulating;  // FAR 25.109(c)(2)
  std::optional<double> antiskid_efficiency = std::nullopt;   // a demonstrated one instead
  bool operator==(const SurfaceFrictionData&) const = default;
};

// The wheels' ratings the TOLD card checks (docs/method.md, "TOLD"): the
// energy one brake may absorb in a stop and the number of brakes sharing it
// (given together: the brake-energy speed), and the tires' rated ground
// speed (the tire speed check). Each absent: that figure is not on the card.
struct BrakesAndTires {
  std::optional<double> brake_energy_limit_ft_lb = std::nullopt;  // per brake
  std::optional<int> braked_wheels = std::nullopt;
  std::optional<double> tire_speed_limit_kt = std::nullopt;  // ground speed
  bool operator==(const BrakesAndTires&) const = default;
};

struct AircraftDefinition {
  std::string name;
  Configuration configuration = Configuration::externally_blown_flap;
  double wing_area_ft2 = 0.0;             // S
  double wing_span_ft = 0.0;              // BW (not used by the equations)
  double quarter_chord_height_ft = 0.0;   // C4HT
  double wing_incidence_deg = 0.0;        // WINCD
  double flat_plate_drag_area_ft2 = 0.0;  // FBP
  CoefficientIncrement lift_dumpers;         // DCLSP, DCDSP
  CoefficientIncrement engine_out_controls;  // EODCL, EODCD
  AlphaLimits takeoff_limits;
  AlphaLimits landing_limits;
  AeroTableData aero_tables;
  PropulsionData propulsion;
  // Beyond the 1973 decks; absent, nothing changes.
  std::optional<SurfaceFrictionData> surface_friction = std::nullopt;
  std::optional<double> max_crosswind_kt = std::nullopt;  // demonstrated crosswind (FAR 25.237)
  std::optional<BrakesAndTires> brakes_and_tires = std::nullopt;  // the TOLD card's brake and tire limits
  bool operator==(const AircraftDefinition&) const = default;
};

// Throws InvalidInput naming the first field that breaks a rule.
void validate(const AircraftDefinition& definition);

struct PropulsionTables {
  Table1D max_gross_thrust_lb, ram_drag_lb, idle_gross_thrust_lb, slot_thrust_lb,
      reverse_thrust_lb, windmill_drag_lb;
};

// A validated aircraft with its tables built. Immutable; share it freely.
class Aircraft {
 public:
  static std::shared_ptr<const Aircraft> build(AircraftDefinition definition);

  const AircraftDefinition& definition() const { return definition_; }
  const AeroTable& aero_table() const { return aero_; }
  const PropulsionTables& propulsion_tables() const { return propulsion_; }

 private:
  explicit Aircraft(AircraftDefinition definition);
  AircraftDefinition definition_;
  AeroTable aero_;
  PropulsionTables propulsion_;
};

}  // namespace milstol
