#include "summary_figures.hpp"

#include <cstdio>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"
#include "random_cases.hpp"
#include "test_aircraft.hpp"

namespace milstol::fixtures {
namespace {

struct Case {
  std::string name;
  const Aircraft* aircraft;
  Conditions conditions;
  TakeoffRules takeoff;
  LandingRules landing;
  SolveOptions options;
};

class Recorder {
 public:
  explicit Recorder(std::vector<Figure>& out) : out_(out) {}
  void start(const std::string& prefix) { prefix_ = prefix; }
  void number(const char* field, double value) { out_.push_back({prefix_ + field, true, value, {}}); }
  void text(const char* field, std::string value) { out_.push_back({prefix_ + field, false, 0, std::move(value)}); }
  void warnings(const std::vector<Warning>& warnings) {
    text("warning_count", std::to_string(warnings.size()));
    for (size_t i = 0; i < warnings.size(); ++i) {
      const Warning& w = warnings[i];
      out_.push_back({prefix_ + "warning/" + std::to_string(i), false, 0,
                      w.code + " " + to_string(w.severity) + " " + w.message});
    }
  }

 private:
  std::vector<Figure>& out_;
  std::string prefix_;
};

void record(Recorder& r, const TakeoffResult& t) {
  r.text("status", to_string(t.status));
  r.number("v1_kt", t.v1_kt);
  r.number("vr_kt", t.vr_kt);
  r.number("vlof_kt", t.vlof_kt);
  r.number("vstall_kt", t.vstall_kt);
  r.number("vmcg_kt", t.vmcg_kt);
  r.number("vmca_kt", t.vmca_kt);
  r.number("continued_distance_ft", t.continued_distance_ft);
  r.number("continued_time_s", t.continued_time_s);
  r.number("aborted_distance_ft", t.aborted_distance_ft);
  r.number("aborted_time_s", t.aborted_time_s);
  r.number("balanced_field_length_ft", t.balanced_field_length_ft);
  r.number("ground_run_to_v1_ft", t.ground_run_to_v1_ft);
  r.number("ground_run_to_v1_s", t.ground_run_to_v1_s);
  r.number("v1_to_vr_ft", t.v1_to_vr_ft);
  r.number("v1_to_vr_s", t.v1_to_vr_s);
  r.number("rotation_ft", t.rotation_ft);
  r.number("rotation_s", t.rotation_s);
  r.number("stop_from_v1_ft", t.stop_from_v1_ft);
  r.number("stop_from_v1_s", t.stop_from_v1_s);
  r.text("balance_iterations", std::to_string(t.balance_iterations));
  r.number("liftoff_alpha_deg", t.liftoff_alpha_deg);
  r.number("liftoff_cl", t.liftoff_cl);
  r.number("liftoff_cd", t.liftoff_cd);
  r.number("liftoff_speed_factor", t.liftoff_speed_factor);
  r.text("liftoff_speed_set_by_stall", t.liftoff_speed_set_by_stall ? "true" : "false");
  r.number("climb_rate_at_liftoff_fpm", t.climb_rate_at_liftoff_fpm);
  r.text("stall_iterations", std::to_string(t.stall_iterations));
  r.text("history_rows", std::to_string(t.history.size()));
  r.warnings(t.warnings);
}

void record(Recorder& r, const LandingResult& l) {
  r.text("status", to_string(l.status));
  r.number("approach_speed_kt", l.approach_speed_kt);
  r.number("stall_speed_kt", l.stall_speed_kt);
  r.number("approach_speed_factor", l.approach_speed_factor);
  r.number("glide_slope_deg", l.glide_slope_deg);
  r.number("touchdown_alpha_deg", l.touchdown_alpha_deg);
  r.number("touchdown_theta_deg", l.touchdown_theta_deg);
  r.number("touchdown_sink_rate_fpm", l.touchdown_sink_rate_fpm);
  r.number("touchdown_throttle", l.touchdown_throttle);
  r.number("obstacle_alpha_deg", l.obstacle_alpha_deg);
  r.number("climb_rate_available_touchdown_fpm", l.climb_rate_available_touchdown_fpm);
  r.number("climb_rate_available_obstacle_fpm", l.climb_rate_available_obstacle_fpm);
  r.number("air_distance_ft", l.air_distance_ft);
  r.number("air_time_s", l.air_time_s);
  r.number("nosedown_distance_ft", l.nosedown_distance_ft);
  r.number("nosedown_time_s", l.nosedown_time_s);
  r.number("nosedown_speed_kt", l.nosedown_speed_kt);
  r.number("braking_distance_ft", l.braking_distance_ft);
  r.number("braking_time_s", l.braking_time_s);
  r.number("ground_distance_ft", l.ground_distance_ft);
  r.number("ground_time_s", l.ground_time_s);
  r.number("total_distance_ft", l.total_distance_ft);
  r.number("total_time_s", l.total_time_s);
  r.text("stall_iterations", std::to_string(l.stall_iterations));
  r.text("history_rows", std::to_string(l.history.size()));
  r.warnings(l.warnings);
}

std::vector<Case> cases(const Aircraft& sample, const Aircraft& mechanical, const Aircraft& blown) {
  const Conditions c = reference::sample_conditions();
  const TakeoffRules t = reference::sample_takeoff_rules();
  const LandingRules l = reference::sample_landing_rules();
  TakeoffRules t_on_breakpoint = t;  // the sample's flap axis is 0, 30, 60, 80 deg
  t_on_breakpoint.flap_deg = 30;
  LandingRules l_on_breakpoint = l;
  l_on_breakpoint.flap_deg = 60;
  Conditions tailwind = c;
  tailwind.headwind_kt = -5;
  Conditions heavy = c;
  heavy.weight_lb = 175000;

  Conditions test_c;  // as configurations_test.cpp, whose aircraft tabulate flaps 0, 20, 40, 60 deg
  test_c.runway_altitude_ft = 1000;
  const TakeoffRules test_t = test_takeoff_rules();
  const LandingRules test_l = test_landing_rules();
  TakeoffRules test_t_between = test_t;  // and a VMCG low enough that the field balances
  test_t_between.flap_deg = 30;
  test_t_between.vmcg_kt = 50;
  LandingRules test_l_between = test_l;
  test_l_between.flap_deg = 50;
  Conditions mechanical_c = test_c;
  mechanical_c.weight_lb = 100000;
  Conditions blown_c = test_c;
  blown_c.weight_lb = 90000;
  Conditions between_c = test_c;
  between_c.weight_lb = 110000;

  SolveOptions with_history, converged;
  with_history.record_history = true;
  converged.accuracy.mode = Accuracy::converged;
  std::vector<Case> out = {
      {"sample", &sample, c, t, l, with_history},
      {"sample-converged", &sample, c, t, l, converged},
      {"sample-flaps-on-breakpoints", &sample, c, t_on_breakpoint, l_on_breakpoint, {}},
      {"sample-tailwind", &sample, tailwind, t, l, {}},
      {"sample-heavy", &sample, heavy, t, l, {}},
      {"sample-stall-sets-liftoff", &sample, c, stall_set_liftoff_rules(), l, {}},
      {"mechanical-flap", &mechanical, mechanical_c, test_t, test_l, with_history},
      {"mechanical-flap-between-breakpoints", &mechanical, between_c, test_t_between, test_l_between, {}},
      {"mechanical-flap-converged", &mechanical, mechanical_c, test_t, test_l, converged},
      {"internally-blown", &blown, blown_c, test_t, test_l, with_history},
      {"internally-blown-between-breakpoints", &blown, between_c, test_t_between, test_l_between, {}},
      {"internally-blown-converged", &blown, blown_c, test_t, test_l, converged},
  };
  Draw d(31);
  for (int i = 0; i < 9; ++i) {
    const Conditions random = random_conditions(d);
    out.push_back({"random-" + std::to_string(i), &sample, random, i < 6 ? t : stall_set_liftoff_rules(), l, {}});
  }
  return out;
}

}  // namespace

std::vector<Figure> summary_figures() {
  const auto sample = Aircraft::build(reference::sample_aircraft());
  const auto mechanical = Aircraft::build(mechanical_flap_aircraft());
  const auto blown = Aircraft::build(internally_blown_aircraft());
  std::vector<Figure> out;
  Recorder r(out);
  for (const Case& k : cases(*sample, *mechanical, *blown)) {
    r.start(k.name + "/takeoff/");
    record(r, solve_takeoff(*k.aircraft, k.conditions, k.takeoff, k.options));
    r.start(k.name + "/landing/");
    record(r, solve_landing(*k.aircraft, k.conditions, k.landing, k.options));
  }
  return out;
}

void write_figures(std::ostream& out, const std::vector<Figure>& figures) {
  for (const Figure& f : figures) {
    if (f.numeric) {
      char value[32];
      std::snprintf(value, sizeof value, "%.17g", f.number);
      out << "N " << f.key << ' ' << value << '\n';
    } else {
      out << "T " << f.key << ' ' << f.text << '\n';
    }
  }
}

std::vector<Figure> read_figures(std::istream& in) {
  std::vector<Figure> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t key_end = line.find(' ', 2);
    if (line.size() < 3 || (line[0] != 'N' && line[0] != 'T') || line[1] != ' ' || key_end == std::string::npos)
      throw std::runtime_error("summary figures: cannot read line: " + line);
    Figure f;
    f.key = line.substr(2, key_end - 2);
    f.numeric = line[0] == 'N';
    const std::string value = line.substr(key_end + 1);
    if (f.numeric) {
      char* end = nullptr;
      f.number = std::strtod(value.c_str(), &end);  // reads back %.17g exactly, "nan" and "inf" too
      if (end == value.c_str() || *end != '\0') throw std::runtime_error("summary figures: not a number: " + line);
    } else {
      f.text = value;
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace milstol::fixtures
