// Sensitivities by differences of solver runs, written once for both phases.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analyses/phase.hpp"
#include "milstol/analyses.hpp"
#include "validation.hpp"

namespace milstol {
namespace {

struct Axis {
  const char* variable;
  const char* unit;
  double per_unit;  // the derivative is reported per this many of the variable's units
  double step;
  Conditions base;  // the point differenced about
  bool base_is_the_run;  // `base` is the report's base conditions: its run serves as f(x0)
  double x0;
  // Below it a central difference's lower run is not trusted (the 1973
  // equations mishandle a tailwind at the start of the run).
  double central_floor;
  Conditions (*at)(Conditions, double);
};

bool admissible(const Conditions& c) {
  try {
    validate(c);
    return true;
  } catch (const InvalidInput&) {
    return false;
  }
}

std::string text(double x) {
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void append(std::string& note, const std::string& more) {
  if (!note.empty()) note += "; ";
  note += more;
}

template <class Rules>
SensitivityReport sensitivities(const Aircraft& aircraft, const Conditions& conditions, const Rules& rules,
                                const SolveOptions& options, const SensitivitySteps& steps) {
  validate(conditions);
  validate(rules);
  check::positive(steps.weight_lb, "steps/weight_lb");
  check::positive(steps.altitude_ft, "steps/altitude_ft");
  check::positive(steps.temperature_F, "steps/temperature_F");
  check::positive(steps.headwind_kt, "steps/headwind_kt");

  SensitivityReport report;
  SolveOptions quiet = options;
  quiet.record_history = false;
  auto run = [&](const Conditions& c) {
    ++report.solver_runs;
    return detail::solve(aircraft, c, rules, quiet);
  };
  using Result = decltype(run(conditions));
  const Result base = run(conditions);
  const detail::Reading base_reading = detail::read(base);
  report.base_value_ft = base_reading.distance_ft;
  report.base_valid = base_reading.solved;
  report.base_status = base_reading.status;

  // The temperature is differenced about the day's temperature at the
  // runway altitude, held constant by a user temperature; a standard or MIL
  // day lapses above the runway, so its own run is not the base point.
  const bool user_day = conditions.atmosphere.day == DayType::user_temperature;
  const double t0_F = user_day ? conditions.atmosphere.temperature_F
                               : atmosphere(conditions.runway_altitude_ft, conditions.atmosphere).temperature_F;
  Conditions at_t0 = conditions;
  at_t0.atmosphere = {DayType::user_temperature, t0_F};
  constexpr double no_floor = -std::numeric_limits<double>::infinity();

  const Axis axes[] = {
      {"weight", "ft per 1000 lb", 1000.0, steps.weight_lb, conditions, true, conditions.weight_lb, no_floor,
       [](Conditions c, double x) { c.weight_lb = x; return c; }},
      {"runway_altitude", "ft per 1000 ft", 1000.0, steps.altitude_ft, conditions, true,
       conditions.runway_altitude_ft, no_floor, [](Conditions c, double x) { c.runway_altitude_ft = x; return c; }},
      {"temperature", "ft per deg F", 1.0, steps.temperature_F, at_t0, user_day, t0_F, no_floor,
       [](Conditions c, double x) { c.atmosphere.temperature_F = x; return c; }},
      {"headwind", "ft per kt", 1.0, steps.headwind_kt, conditions, true, conditions.headwind_kt, 0.0,
       [](Conditions c, double x) { c.headwind_kt = x; return c; }},
  };

  for (const Axis& axis : axes) {
    Sensitivity s;
    s.variable = axis.variable;
    s.unit = axis.unit;
    s.step = axis.step;
    const double h = axis.step, x0 = axis.x0;
    auto ok = [&](double x) { return admissible(axis.at(axis.base, x)); };
    // Offsets (in steps) of the runs and their weights in the difference.
    std::vector<double> offsets, weights;
    double signed_h = h;
    if (x0 - h >= axis.central_floor && ok(x0 - h) && ok(x0 + h)) {
      offsets = {-1, 1};
      weights = {-1, 1};
    } else if (ok(x0 + h) && ok(x0 + 2 * h)) {
      s.scheme = DifferenceScheme::forward;
      offsets = {0, 1, 2};
      weights = {-3, 4, -1};
    } else if (x0 - 2 * h >= axis.central_floor && ok(x0 - h) && ok(x0 - 2 * h)) {
      // At the top of the range: the one-sided difference looks down, which
      // the negative step says.
      s.scheme = DifferenceScheme::forward;
      signed_h = -h;
      s.step = -h;
      offsets = {0, 1, 2};
      weights = {-3, 4, -1};
    } else {
      s.note = "no step of " + text(h) + " either side of " + text(x0) + " stays within the valid range";
      report.sensitivities.push_back(std::move(s));
      continue;
    }

    std::vector<Result> runs;
    s.valid = true;
    for (double k : offsets) {
      const double x = x0 + k * signed_h;
      runs.push_back(k == 0 && axis.base_is_the_run ? base : run(axis.at(axis.base, x)));
      const detail::Reading r = detail::read(runs.back());
      if (!r.solved) {
        s.valid = false;
        append(s.note, "the run at " + s.variable + " " + text(x) + " ended " + r.status);
      }
    }
    for (size_t i = 1; i < runs.size(); ++i) {
      const std::string change = detail::discrete_change(runs[i - 1], runs[i]);
      if (change.empty()) continue;
      s.spans_jump = true;
      append(s.note, "spans a jump: " + change);
    }
    if (s.valid) {
      double sum = 0;
      for (size_t i = 0; i < runs.size(); ++i) sum += weights[i] * detail::read(runs[i]).distance_ft;
      s.value = sum / (2 * signed_h) * axis.per_unit;
    }
    report.sensitivities.push_back(std::move(s));
  }
  return report;
}

}  // namespace

SensitivityReport takeoff_sensitivities(const Aircraft& aircraft, const Conditions& conditions,
                                        const TakeoffRules& rules, const SolveOptions& options,
                                        const SensitivitySteps& steps) {
  return sensitivities(aircraft, conditions, rules, options, steps);
}

SensitivityReport landing_sensitivities(const Aircraft& aircraft, const Conditions& conditions,
                                        const LandingRules& rules, const SolveOptions& options,
                                        const SensitivitySteps& steps) {
  return sensitivities(aircraft, conditions, rules, options, steps);
}

}  // namespace milstol
