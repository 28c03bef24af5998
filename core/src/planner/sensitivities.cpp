// Sensitivities by differences of solver runs, written once for both phases.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "planner/phase.hpp"
#include "milstol/planner.hpp"
#include "validation.hpp"

namespace milstol {
namespace {

struct Axis {
  const char* variable;
  const char* unit;
  const char* own_unit;  // the variable's own unit, for the notes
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

// Up to `decimals` decimals, trailing zeros dropped.
std::string text(double x, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string signed_ft(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.1f ft", x);
  return buf;
}

void append(std::string& note, const std::string& more) {
  if (!note.empty()) note += "; ";
  note += more;
}

template <class Rules>
SensitivityReport sensitivities(const Aircraft& aircraft, const Conditions& given, const Rules& rules,
                                const SolveOptions& options, const SensitivitySteps& steps) {
  validate(given);
  validate(rules);
  check::positive(steps.weight_lb, "steps/weight_lb");
  check::positive(steps.altitude_ft, "steps/altitude_ft");
  check::positive(steps.temperature_F, "steps/temperature_F");
  check::positive(steps.headwind_kt, "steps/headwind_kt");
  check::positive(steps.slope_percent, "steps/slope_percent");
  check::positive(steps.wind_kt, "steps/wind_kt");
  // A field pressure and a temperature become the pressure altitude and the
  // user day the altitude and temperature axes vary (the same runs).
  const Conditions conditions = normalized(given);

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

  std::vector<Axis> axes = {
      {"weight", "ft per 1000 lb", "lb", 1000.0, steps.weight_lb, conditions, true, conditions.weight_lb, no_floor,
       [](Conditions c, double x) { c.weight_lb = x; return c; }},
      {"runway_altitude", "ft per 1000 ft", "ft", 1000.0, steps.altitude_ft, conditions, true,
       conditions.runway_altitude_ft, no_floor, [](Conditions c, double x) { c.runway_altitude_ft = x; return c; }},
      {"temperature", "ft per deg F", "deg F", 1.0, steps.temperature_F, at_t0, user_day, t0_F, no_floor,
       [](Conditions c, double x) { c.atmosphere.temperature_F = x; return c; }},
      {"headwind", "ft per kt", "kt", 1.0, steps.headwind_kt, conditions, true, conditions.headwind_kt, 0.0,
       [](Conditions c, double x) { c.headwind_kt = x; return c; }},
  };
  // The runway's slope and the reported wind's speed (its direction held),
  // when the conditions have them.
  if (conditions.runway)
    axes.push_back({"runway_slope", "ft per percent", "percent", 1.0, steps.slope_percent, conditions, true,
                    conditions.runway->slope_percent, no_floor,
                    [](Conditions c, double x) { c.runway->slope_percent = x; return c; }});
  if (conditions.wind)
    axes.push_back({"wind_speed", "ft per kt", "kt", 1.0, steps.wind_kt, conditions, true, conditions.wind->speed_kt,
                    0.0, [](Conditions c, double x) {
                      c.wind->speed_kt = x;
                      if (c.wind->gust_kt) c.wind->gust_kt = std::max(*c.wind->gust_kt, x);
                      return c;
                    }});

  for (const Axis& axis : axes) {
    Sensitivity s;
    s.variable = axis.variable;
    s.unit = axis.unit;
    s.step = axis.step;
    const double h = axis.step, x0 = axis.x0;
    auto ok = [&](double x) { return admissible(axis.at(axis.base, x)); };
    // A run's distance, or (once for each run) a note that it has none.
    auto solved = [&](const Result& r, double x) {
      const detail::Reading reading = detail::read(r);
      if (!reading.solved) append(s.note, "the run at " + s.variable + " " + text(x) + " ended " + reading.status);
      return reading.solved;
    };
    auto f = [](const Result& r) { return detail::read(r).distance_ft; };

    if (x0 - h >= axis.central_floor && ok(x0 - h) && ok(x0 + h)) {
      // Central, unless a discrete change lies within the step: each side is
      // compared with the run at x0, and a side that shares its choices gives
      // a one-sided slope.
      const Result lo = run(axis.at(axis.base, x0 - h));
      const Result hi = run(axis.at(axis.base, x0 + h));
      const Result mid = axis.base_is_the_run ? base : run(axis.at(axis.base, x0));
      const bool lo_ok = solved(lo, x0 - h), mid_ok = solved(mid, x0), hi_ok = solved(hi, x0 + h);
      s.valid = lo_ok && mid_ok && hi_ok;
      if (!s.valid) {
        report.sensitivities.push_back(std::move(s));
        continue;
      }
      const std::string below = detail::discrete_change(lo, mid), above = detail::discrete_change(mid, hi);
      if (below.empty() && above.empty()) {
        s.value = (f(hi) - f(lo)) / (2 * h) * axis.per_unit;
      } else if (!below.empty() && !above.empty()) {
        s.spans_jump = true;
        s.valid = false;
        s.note = "discrete changes on both sides within the step: use a smaller step";
      } else {
        s.spans_jump = true;
        const bool up = below.empty();  // the change is above x0: the slope looks down
        s.scheme = up ? DifferenceScheme::backward : DifferenceScheme::forward;
        const double rise = up ? f(mid) - f(lo) : f(hi) - f(mid);  // slope x h
        s.value = rise / h * axis.per_unit;
        s.jump_ft = (up ? f(hi) - f(mid) : f(mid) - f(lo)) - rise;
        s.note = (up ? above : below) + " lies between " + text(up ? x0 : x0 - h) + " and " +
                 text(up ? x0 + h : x0) + " " + axis.own_unit + " (" + signed_ft(s.jump_ft) +
                 "); the slope is the " + to_string(s.scheme) + " difference";
      }
      report.sensitivities.push_back(std::move(s));
      continue;
    }

    // Second-order one-sided: near a zero headwind, or at an end of the
    // valid range. A discrete change within it is only flagged.
    double signed_h = h;
    if (ok(x0 + h) && ok(x0 + 2 * h)) {
      s.scheme = DifferenceScheme::forward;
    } else if (x0 - 2 * h >= axis.central_floor && ok(x0 - h) && ok(x0 - 2 * h)) {
      // At the top of the range: the one-sided difference looks down, which
      // the negative step says.
      s.scheme = DifferenceScheme::forward;
      signed_h = -h;
      s.step = -h;
    } else {
      s.note = "no step of " + text(h) + " either side of " + text(x0) + " stays within the valid range";
      report.sensitivities.push_back(std::move(s));
      continue;
    }

    std::vector<Result> runs;
    s.valid = true;
    for (int k = 0; k <= 2; ++k) {
      const double x = x0 + k * signed_h;
      runs.push_back(k == 0 && axis.base_is_the_run ? base : run(axis.at(axis.base, x)));
      if (!solved(runs.back(), x)) s.valid = false;
    }
    for (size_t i = 1; i < runs.size(); ++i) {
      // Worded from the lower value to the upper one.
      const std::string change = signed_h > 0 ? detail::discrete_change(runs[i - 1], runs[i])
                                              : detail::discrete_change(runs[i], runs[i - 1]);
      if (change.empty()) continue;
      s.spans_jump = true;
      append(s.note, "spans a jump: " + change);
    }
    if (s.valid) s.value = (-3 * f(runs[0]) + 4 * f(runs[1]) - f(runs[2])) / (2 * signed_h) * axis.per_unit;
    report.sensitivities.push_back(std::move(s));
  }
  // The surface is a report, not a number: its effect is the difference
  // from the same runway dry.
  if (conditions.runway && conditions.runway->surface) {
    Sensitivity s;
    s.variable = "surface";
    s.unit = "ft against dry";
    s.scheme = DifferenceScheme::comparison;
    Conditions dry = conditions;
    dry.runway->surface = Surface{};
    dry.runway->surface->condition = SurfaceCondition::dry;
    const Result on_dry = run(dry);
    const detail::Reading dry_reading = detail::read(on_dry);
    s.valid = base_reading.solved && dry_reading.solved;
    if (!dry_reading.solved) s.note = std::string("the run on the dry runway ended ") + dry_reading.status;
    if (!base_reading.solved) append(s.note, std::string("the base run ended ") + base_reading.status);
    if (s.valid) s.value = base_reading.distance_ft - dry_reading.distance_ft;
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
