#include "told_text.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>

namespace milstol::api {
namespace {

using nlohmann::json;

constexpr int width = 72;

const json& member(const json& j, const char* key) {
  static const json null_value;  // never written: a shared null to point at
  if (!j.is_object()) return null_value;
  const auto it = j.find(key);
  return it == j.end() ? null_value : *it;
}

bool is_number(const json& j) { return j.is_number(); }

// A whole number with thousands separators: 2410 -> "2,410".
std::string grouped(double v) {
  const long long n = std::llround(v);
  std::string digits = std::to_string(n < 0 ? -n : n);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<size_t>(i), ",");
  if (n < 0) digits.insert(digits.begin(), '-');
  return digits;
}

std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string signed_fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%+.*f", decimals, v);
  return text;
}

// "84 KT" from a card speed, "--" without one.
std::string card_kt(const json& speed) {
  const json& kt = member(speed, "card_kt");
  return is_number(kt) ? grouped(kt.get<double>()) + " KT" : "--";
}

std::string card_ft(const json& distance) {
  const json& ft = member(distance, "card_ft");
  return is_number(ft) ? grouped(ft.get<double>()) + " FT" : "--";
}

std::string ft(const json& v) { return is_number(v) ? grouped(v.get<double>()) + " ft" : "--"; }

// "balanced_at_vmcg" -> "BALANCED AT VMCG".
std::string words(const json& status) {
  std::string s = status.is_string() ? status.get<std::string>() : "--";
  for (char& c : s) c = c == '_' ? ' ' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lower_words(const json& status) {
  std::string s = status.is_string() ? status.get<std::string>() : "--";
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

class Card {
 public:
  void rule(char c) { text_ += std::string(width, c) + "\n"; }
  void heading(const std::string& left, const std::string& right) {
    const int pad = width - static_cast<int>(left.size()) - static_cast<int>(right.size());
    text_ += left + std::string(pad > 1 ? pad : 1, ' ') + right + "\n";
  }
  // A label, its value right-aligned in a column, and a note after it.
  void row(const std::string& label, const std::string& value, const std::string& note = "") {
    char text[256];
    std::snprintf(text, sizeof text, "  %-23s%10s  ", label.c_str(), value.c_str());
    wrapped(text, note);
  }
  // `first` then `note`, wrapped at spaces to the card's width, each further
  // line indented to where the note began.
  void wrapped(const std::string& first, const std::string& note) {
    std::string line = first;
    const size_t column = first.size();
    size_t start = 0;
    while (start < note.size()) {
      size_t end = note.size();
      if (column + (end - start) > static_cast<size_t>(width)) {
        const size_t space = note.rfind(' ', start + (width - column));
        end = space != std::string::npos && space > start ? space : std::min(note.size(), start + (width - column));
      }
      line += note.substr(start, end - start);
      start = end;
      while (start < note.size() && note[start] == ' ') ++start;
      if (start < note.size()) {
        text_ += line + "\n";
        line = std::string(column, ' ');
      }
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text_ += line + "\n";
  }
  void plain(const std::string& line) { text_ += line + "\n"; }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

void inputs(Card& out, const json& head, const json& card, const std::string& aircraft_name) {
  const json& c = member(head, "conditions");
  const json& runway = member(card, "runway");
  out.heading("MILSTOL TOLD CARD", "military rules (milstol-1973)");
  out.plain("AIRCRAFT  " + aircraft_name);
  out.plain("          id " + member(head, "aircraft_id").get<std::string>());
  std::string day = lower_words(member(member(c, "atmosphere"), "day"));
  const json& temperature = member(runway, "temperature_F");
  out.plain("WEIGHT    " + grouped(member(card, "weight_lb").get<double>()) + " lb    PRESSURE ALT " +
            ft(member(runway, "pressure_altitude_ft")) + "    OAT " +
            (is_number(temperature) ? fixed(temperature.get<double>(), 0) + " F" : "--") + " (" + day + " day)");
  const json& declared = member(runway, "declared_distances");
  out.plain("RUNWAY    TORA " + ft(member(declared, "takeoff_run_available_ft")) + "   TODA " +
            ft(member(declared, "takeoff_distance_available_ft")) + "   ASDA " +
            ft(member(declared, "accelerate_stop_distance_available_ft")) + "   LDA " +
            ft(member(declared, "landing_distance_available_ft")));
  const json& slope = member(runway, "slope_percent");
  const json& friction = member(runway, "braking_friction");
  out.plain("          slope " + (is_number(slope) ? signed_fixed(slope.get<double>(), 1) + " %" : "--") +
            "   braking " + (is_number(friction) ? fixed(friction.get<double>(), 2) : "--") + " (" +
            member(runway, "braking_source").get<std::string>() + ")");
  const json& wind = member(runway, "wind");
  const json& headwind = member(runway, "headwind_used_kt");
  std::string wind_line = "WIND      headwind used " +
                          (is_number(headwind) ? signed_fixed(headwind.get<double>(), 1) + " kt" : "--");
  if (wind.is_object())
    wind_line += "   crosswind " + fixed(std::abs(member(wind, "crosswind_kt").get<double>()), 1) + " kt";
  const json& within = member(runway, "crosswind_within_limit");
  if (within.is_boolean()) wind_line += within.get<bool>() ? " (within limit)" : " (BEYOND LIMIT)";
  out.plain(wind_line);
}

void decision(Card& out, const json& t) {
  const json& d = member(t, "decision");
  const std::string status = member(d, "status").get<std::string>();
  if (status == "exists") {
    // At a weight limit the bounds meet: rounded to their safe sides they
    // cross, so the window is printed to a tenth of a knot.
    const json &lower = member(d, "lower"), &upper = member(d, "upper");
    const bool crossed = member(lower, "card_kt").get<double>() > member(upper, "card_kt").get<double>();
    const std::string window = crossed ? fixed(member(lower, "kt").get<double>(), 1) + "-" +
                                             fixed(member(upper, "kt").get<double>(), 1)
                                       : grouped(member(lower, "card_kt").get<double>()) + "-" +
                                             grouped(member(upper, "card_kt").get<double>());
    out.row("S1 DECISION SPEED", card_kt(member(d, "s1")),
            "by " + lower_words(member(d, "upper_set_by")) + "; window " + window);
  } else {
    out.row("S1 DECISION SPEED", "NONE",
            "short by " + fixed(member(d, "shortfall_kt").get<double>(), 1) + " kt: " +
                lower_words(member(d, "lower_set_by")) + " " + card_kt(member(d, "lower")) + " above " +
                lower_words(member(d, "upper_set_by")) + " " + card_kt(member(d, "upper")));
  }
  const json& refusal = member(t, "refusal");
  std::string refusal_note = "stop " + grouped(member(refusal, "accelerate_stop_distance_ft").get<double>()) +
                             " / ASDA " + ft(member(refusal, "available_ft"));
  if (member(refusal, "status") == "above_liftoff_speed") refusal_note = "VLOF: " + refusal_note;
  out.row("REFUSAL SPEED", card_kt(member(refusal, "speed")), refusal_note);
  const json& go = member(t, "minimum_go");
  const bool to_screen = member(go, "to_screen").get<bool>();
  const std::string go_status = member(go, "status").get<std::string>();
  const json& go_ft = member(go, "go_distance_ft");
  std::string go_note = "go " + (is_number(go_ft) ? grouped(go_ft.get<double>()) : std::string("--")) +
                        (to_screen ? " / TODA " : " / TORA ") + ft(member(go, "available_ft"));
  std::string go_speed = card_kt(member(go, "speed"));
  if (go_status == "from_brake_release") {
    go_speed = "ANY";  // the go fits with the engine failed at brake release
    go_note = "from rest: " + go_note.substr(3);
  }
  if (go_status == "above_rotation_speed") go_note = "no failure speed up to VR fits";
  if (go_status == "screen_not_reached") go_note = "engine-out climb misses the screen";
  out.row("MINIMUM GO SPEED", go_speed, go_note);
  const json& brake = member(t, "brake_energy");
  if (member(brake, "status") == "not_given")
    out.row("BRAKE ENERGY SPEED (VB)", "--", "no brake limit given");
  else
    out.row("BRAKE ENERGY SPEED (VB)", card_kt(member(brake, "speed")),
            "limit " + grouped(member(brake, "limit_per_brake_ft_lb").get<double>()) + " ft-lb/brake");
}

void takeoff(Card& out, const json& t) {
  const json& cfl_check = member(t, "critical_field_length_check");
  out.row("CRITICAL FIELD LENGTH", card_ft(member(t, "critical_field_length")),
          (member(cfl_check, "fits") == true ? "fits TORA " : "EXCEEDS TORA ") +
              ft(member(cfl_check, "available_ft")));
  out.row("CRIT ENG FAILURE SPEED", card_kt(member(t, "critical_engine_failure_speed")), "V1 of the CFL");
  out.row("VMCG / VMCA",
          grouped(member(member(t, "vmcg"), "card_kt").get<double>()) + " / " + card_kt(member(t, "vmca")));
  out.row("ROTATION (VR)", card_kt(member(t, "rotation_speed")));
  out.row("LIFTOFF (VLOF)", card_kt(member(t, "liftoff_speed")), "engine out");
  const std::string screen = grouped(member(t, "screen_height_ft").get<double>()) + " ft";
  out.row("CLIMB-OUT SPEED", card_kt(member(t, "climb_out_speed")), "all engines at " + screen);
  const json& check = member(t, "acceleration_check");
  if (check.is_object())
    out.row("ACCELERATION CHECK", grouped(member(check, "speed_kt").get<double>()) + " KT",
            "at " + card_ft(member(check, "distance")) + ", " + fixed(member(check, "time_s").get<double>(), 1) +
                " s");
  else
    out.row("ACCELERATION CHECK", "--", "no S1");
  const json& climb = member(t, "engine_out_climb");
  out.row("ENGINE-OUT CLIMB", signed_fixed(member(climb, "gradient_percent").get<double>(), 2) + " %",
          grouped(member(climb, "climb_rate_fpm").get<double>()) + " ft/min" +
              (member(climb, "climbs") == true ? "" : "; DOES NOT CLIMB"));
  out.row("ALL ENGINES GROUND RUN", card_ft(member(t, "all_engines_ground_run")));
  out.row("ALL ENGINES TO " + screen, card_ft(member(t, "all_engines_to_screen")));
  out.row("ENGINE OUT AT S1 TO LOF", card_ft(member(t, "engine_out_to_liftoff")));
  const json& zero = member(t, "reference_zero");
  out.row("REFERENCE ZERO (" + screen + ")", card_ft(zero),
          zero.is_null() ? "not reached, engine out at S1" : "engine out at S1");
  const json& tire = member(t, "tire_speed");
  if (tire.is_object())
    out.row("TIRE SPEED", fixed(member(tire, "ground_speed_kt").get<double>(), 0) + " KT",
            std::string(member(tire, "within") == true ? "within " : "EXCEEDS ") +
                fixed(member(tire, "limit_kt").get<double>(), 0) + " kt limit (ground)");
  else
    out.row("TIRE SPEED", "--", "no tire limit given");
}

void landing(Card& out, const json& l) {
  out.heading("LANDING  " + grouped(member(l, "weight_lb").get<double>()) + " lb", "status: " + words(member(l, "status")));
  out.row("APPROACH SPEED", card_kt(member(l, "approach_speed")));
  out.row("TOUCHDOWN SPEED", card_kt(member(l, "touchdown_speed")), "no flare");
  out.row("AIR DISTANCE", card_ft(member(l, "air_distance")), "from 50 ft");
  out.row("GROUND ROLL", card_ft(member(l, "ground_distance")));
  const json& check = member(l, "total_check");
  const std::string against = member(l, "against_declared_lda") == true ? "LDA " : "TORA ";
  out.row("TOTAL DISTANCE", card_ft(member(l, "total_distance")),
          (member(check, "fits") == true ? "fits " : "EXCEEDS ") + against + ft(member(check, "available_ft")));
  out.row("GO-AROUND, ENGINE OUT", grouped(member(l, "go_around_climb_rate_obstacle_fpm").get<double>()) + " FPM",
          "at 50 ft; " + grouped(member(l, "go_around_climb_rate_touchdown_fpm").get<double>()) + " at touchdown");
}

}  // namespace

std::string told_card_text(const json& head, const json& card, const std::string& aircraft_name) {
  Card out;
  inputs(out, head, card, aircraft_name);
  out.rule('=');
  const json& t = member(card, "takeoff");
  out.heading("TAKEOFF", "card: " + words(member(card, "status")) + "   run: " + words(member(t, "status")));
  if (member(card, "status") == "takeoff_not_solved" || member(card, "status") == "deadline_exceeded") {
    out.plain("  No takeoff figures: the runs did not give them (see the warnings).");
  } else {
    decision(out, t);
    takeoff(out, t);
  }
  const json& l = member(card, "landing");
  if (l.is_object()) {
    out.rule('-');
    landing(out, l);
  }
  const json& warnings = member(card, "warnings");
  if (warnings.is_array() && !warnings.empty()) {
    out.rule('-');
    out.plain("WARNINGS");
    for (const json& w : warnings)
      out.wrapped("  ", member(w, "code").get<std::string>() + ": " + member(w, "message").get<std::string>());
  }
  out.rule('-');
  out.plain("Speeds: knots true airspeed. Limit speeds are rounded to their safe side");
  out.plain("(refusal, S1, VB down; minimum go, approach up), distances up to 10 ft.");
  out.plain("Method: AFFDL-TR-73-21 Vol III Book 2; definitions in docs/method.md.");
  const std::string mode = member(member(head, "accuracy"), "mode").is_string()
                               ? member(member(head, "accuracy"), "mode").get<std::string>()
                               : "faithful";
  out.plain("Accuracy mode: " + mode + ".");
  return out.take();
}

}  // namespace milstol::api
