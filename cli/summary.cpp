#include "summary.hpp"

#include <cmath>
#include <cstdio>

namespace milstol::cli {
namespace {

std::string line(const char* format, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

std::string warnings(const nlohmann::json& result) {
  std::string out;
  for (const auto& w : result.at("warnings"))
    out += "  [" + w.at("severity").get<std::string>() + "] " + w.at("code").get<std::string>() + ": " +
           w.at("message").get<std::string>() + "\n";
  return out;
}

double value(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }

const char* fits(const nlohmann::json& check) { return check.value("fits", false) ? "fits" : "DOES NOT FIT"; }

// The far-25 figures of a takeoff, each against its declared distance.
std::string far25_takeoff(const nlohmann::json& f) {
  std::string out = "  FAR 25\n";
  out += line("  TAKEOFF DISTANCE     = %8.2f FT   (1.15 x ALL ENGINES %.2f FT)\n",
              value(f.at("takeoff_distance").at("distance_ft")),
              value(f.at("takeoff_distance").at("all_engines_factored_ft")));
  out += line("  TAKEOFF RUN          = %8.2f FT\n", value(f.at("takeoff_run").at("distance_ft")));
  out += line("  ACCELERATE-STOP      = %8.2f FT\n", value(f.at("accelerate_stop").at("distance_ft")));
  out += line("  V1                   = %7.2f KTS  (RANGE %.2f", value(f.at("v1_kt")),
              value(f.at("v1_range").at("lowest_kt")));
  out += line(" TO %.2f KTS)\n", value(f.at("v1_range").at("highest_kt")));
  out += line("  SECOND SEGMENT       = %7.2f %%    (REQUIRED %.1f %%)\n",
              value(f.at("second_segment").at("gradient_percent")),
              value(f.at("second_segment").at("required_percent")));
  if (f.contains("declared_distance_checks"))
    for (const auto& [name, check] : f.at("declared_distance_checks").items())
      out += "  " + name + line(": %.2f FT OF %.2f FT, ", value(check.at("required_ft")), value(check.at("available_ft"))) +
             fits(check) + "\n";
  return out;
}

std::string far25_landing(const nlohmann::json& f) {
  std::string out = "  FAR 25\n";
  out += line("  REQUIRED LANDING DISTANCE = %8.1f FT   (FACTOR %.3f)\n", value(f.at("required_landing_distance_ft")),
              value(f.at("operating_factor")));
  if (f.contains("landing_distance_available")) {
    const auto& lda = f.at("landing_distance_available");
    out += line("  LDA %.1f FT, ", value(lda.at("available_ft"))) + fits(lda) + "\n";
  }
  return out;
}

}  // namespace

std::string takeoff_summary(const nlohmann::json& r) {
  std::string out = "TAKEOFF  status " + r.at("status").get<std::string>() + "\n";
  out += warnings(r);
  out += line("  ENGINE FAILURE SPEED = %7.2f KTS\n", r.at("v1_kt").get<double>());
  out += line("  ROTATION SPEED       = %7.2f KTS\n", r.at("vr_kt").get<double>());
  out += line("  LIFTOFF SPEED        = %7.2f KTS\n", r.at("vlof_kt").get<double>());
  out += line("  STALL SPEED          = %7.2f KTS (WITH ONE ENGINE OUT)\n", r.at("vstall_kt").get<double>());
  out += line("  V=0 TO LIFTOFF       DISTANCE = %8.2f FT   TIME = %6.2f SEC\n",
              r.at("continued_distance_ft").get<double>(), r.at("continued_time_s").get<double>());
  out += line("  ABORTED TAKEOFF      DISTANCE = %8.2f FT   TIME = %6.2f SEC\n",
              r.at("aborted_distance_ft").get<double>(), r.at("aborted_time_s").get<double>());
  out += line("  BALANCED FIELD LENGTH = %8.2f FT  (%.0f balancing iterations)\n",
              r.at("balanced_field_length_ft").get<double>(), r.at("balance_iterations").get<double>());
  if (r.contains("far25")) out += far25_takeoff(r.at("far25"));
  return out;
}

std::string landing_summary(const nlohmann::json& r) {
  std::string out = "LANDING  status " + r.at("status").get<std::string>() + "\n";
  out += warnings(r);
  out += line("  GROUND DISTANCE = %8.1f FT   GROUND TIME = %6.2f SEC\n", r.at("ground_distance_ft").get<double>(),
              r.at("ground_time_s").get<double>());
  out += line("  AIR DISTANCE    = %8.1f FT   AIR TIME    = %6.2f SEC\n", r.at("air_distance_ft").get<double>(),
              r.at("air_time_s").get<double>());
  out += line("  TOTAL DISTANCE  = %8.1f FT   TOTAL TIME  = %6.2f SEC\n", r.at("total_distance_ft").get<double>(),
              r.at("total_time_s").get<double>());
  out += line("  APPROACH SPEED  = %6.2f KTS   STALL SPEED = %6.2f KTS\n", r.at("approach_speed_kt").get<double>(),
              r.at("stall_speed_kt").get<double>());
  out += line("  GLIDE SLOPE     = %6.3f DEG\n", r.at("glide_slope_deg").get<double>());
  if (r.contains("far25")) out += far25_landing(r.at("far25"));
  return out;
}

std::string history_table(const nlohmann::json& h) {
  const auto& columns = h.at("columns");
  auto index = [&](const char* name) {
    for (size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    return size_t{0};
  };
  const size_t seg = index("segment"), t = index("time_s"), x = index("distance_ft"), v = index("airspeed_kt"),
               alpha = index("alpha_deg"), theta = index("theta_deg"), at = index("tangential_accel_fps2"),
               cl = index("cl"), cd = index("cd"), lift = index("lift_lb"), drag = index("drag_lb"),
               thrust = index("thrust_lb"), it = index("iteration");
  std::string out =
      "SEG IT    TIME(S)  DISTANCE(FT)  SPEED(KT)  ALPHA(DEG)  THETA(DEG)  AT(F/S/S)        CL        CD"
      "     LIFT(LB)     DRAG(LB)   THRUST(LB)\n";
  for (const auto& r : h.at("rows")) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "%3d %2d %10.3f %13.3f %10.3f %11.3f %11.3f %10.5f %9.5f %9.5f %12.3f %12.3f %12.3f\n",
                  r[seg].get<int>(), r[it].get<int>(), value(r[t]), value(r[x]), value(r[v]), value(r[alpha]),
                  value(r[theta]), value(r[at]), value(r[cl]), value(r[cd]), value(r[lift]), value(r[drag]),
                  value(r[thrust]));
    out += buffer;
  }
  return out;
}

}  // namespace milstol::cli
