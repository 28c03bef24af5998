#include "result_text.hpp"

#include <stdexcept>

#include "history_wire.hpp"
#include "milstol/api/json_text.hpp"
#include "milstol/api/text.hpp"
#include "runway_wire.hpp"

namespace milstol::api {
namespace {

void write_warnings(JsonText& out, const std::vector<Warning>& warnings) {
  out.key("warnings").begin_array();
  for (const Warning& w : warnings)
    out.begin_object()
        .member("code", w.code)
        .member("message", w.message)
        .member("severity", milstol::to_string(w.severity))
        .end_object();
  out.end_array();
}

// A phase's history segments by number: the 1973 program's, and ours
// beyond it.
struct SegmentNames {
  json of_1973;
  json beyond_1973;
};

const SegmentNames& takeoff_segment_names() {
  static const SegmentNames names{{{"1", "liftoff alpha"},
                                   {"2", "VLO increased to avoid ground contact"},
                                   {"3", "R/C available at liftoff, one engine out"},
                                   {"4", "VLO to VR integration step"},
                                   {"5", "conditions after VLO to VR"},
                                   {"6", "VR to V1 integration step"},
                                   {"7", "conditions after VR to V1"},
                                   {"8", "V1 to stop integration step"},
                                   {"9", "conditions after V1 to stop"},
                                   {"10", "V=0 to V1 integration step"},
                                   {"11", "conditions after the ground run to V1"}},
                                  {{"20", "all engines from rest, integration step"},
                                   {"21", "V1 to VR engine out, integration step"},
                                   {"22", "VR to liftoff, integration step"},
                                   {"23", "liftoff to the screen height, integration step"},
                                   {"24", "V1 to rest, integration step"}}};
  return names;
}

const SegmentNames& landing_segment_names() {
  static const SegmentNames names{{{"1", "touchdown alpha"},
                                   {"2", "R/C available at touchdown, one engine out"},
                                   {"3", "obstacle alpha"},
                                   {"4", "R/C available at the obstacle, one engine out"},
                                   {"5", "obstacle to touchdown"},
                                   {"6", "touchdown to nosedown integration step"},
                                   {"7", "conditions at nosedown"},
                                   {"8", "nosedown to stop integration step"},
                                   {"9", "conditions at stop"}},
                                  {{"30", "far-25 glide from the screen, integration step"},
                                   {"31", "far-25 flare, integration step"},
                                   {"32", "far-25 nose lowering, integration step"},
                                   {"33", "far-25 landing roll, integration step"}}};
  return names;
}

// The 1973 segments' names, and the names of the segments beyond the 1973
// program that the history holds (so a 1973 run's history reads as it did).
json with_segments_used(const SegmentNames& segments, const std::vector<HistoryRow>& rows) {
  json out = segments.of_1973;
  for (const HistoryRow& r : rows) {
    const std::string key = std::to_string(r.segment);
    if (!out.contains(key) && segments.beyond_1973.contains(key)) out[key] = segments.beyond_1973[key];
  }
  return out;
}

// Room for a result's text: a history of every step takes about 220 bytes
// a step as rows of 17 digits.
size_t expected_bytes(const std::vector<HistoryRow>& rows, const HistoryOptions& history) {
  return 4096 + (history.detail == HistoryDetail::all ? 256 * rows.size() : 0);
}

// "history", when the request asked for one.
void write_history_member(JsonText& out, const std::vector<HistoryRow>& rows, const HistoryOptions& history,
                          const SegmentNames& segments) {
  if (history.detail == HistoryDetail::none) return;
  write_history(out.key("history"), rows, history, with_segments_used(segments, rows));
}

// What write_runway_results() adds for a run with a runway, a wind or a
// rule set, each member written at its place in key order; finish() checks
// that none was left out.
class RunwayMembers {
 public:
  template <typename Result>
  explicit RunwayMembers(const Result& r) : members_(json::object()) {
    write_runway_results(members_, r);
  }
  void write(JsonText& out, const char* key) {
    const auto it = members_.find(key);
    if (it == members_.end()) return;
    out.key(key).raw(dump_text(*it));
    ++written_;
  }
  void finish() const {
    if (written_ != members_.size()) throw std::logic_error("result_text: a runway result member has no place");
  }

 private:
  json members_;
  size_t written_ = 0;
};

}  // namespace

// Every object's members in key order (JsonText checks it).
std::string result_text(const TakeoffResult& r, const HistoryOptions& history) {
  const bool balanced = r.status == TakeoffStatus::balanced || r.status == TakeoffStatus::balanced_at_vmcg;
  RunwayMembers runway(r);
  JsonText out(expected_bytes(r.history, history));
  out.begin_object()
      .member("aborted_distance_ft", r.aborted_distance_ft)
      .member("aborted_time_s", r.aborted_time_s);
  runway.write(out, "all_engines_path");
  out.member("balance_iterations", r.balance_iterations)
      .member("balanced", balanced)
      .member("balanced_field_length_ft", r.balanced_field_length_ft)
      .member("continued_distance_ft", r.continued_distance_ft)
      .member("continued_time_s", r.continued_time_s);
  runway.write(out, "engine_out_path");
  runway.write(out, "far25");
  write_history_member(out, r.history, history, takeoff_segment_names());
  out.key("liftoff")
      .begin_object()
      .member("alpha_deg", r.liftoff_alpha_deg)
      .member("cd", r.liftoff_cd)
      .member("cl", r.liftoff_cl)
      .member("climb_rate_available_fpm", r.climb_rate_at_liftoff_fpm)
      .member("speed_factor", r.liftoff_speed_factor)
      .member("speed_reference", r.liftoff_speed_set_by_stall ? "vstall" : "vmca")
      .end_object();
  runway.write(out, "runway");
  out.key("segments")
      .begin_object()
      .member("ground_run_to_v1_ft", r.ground_run_to_v1_ft)
      .member("ground_run_to_v1_s", r.ground_run_to_v1_s)
      .member("rotation_ft", r.rotation_ft)
      .member("rotation_s", r.rotation_s)
      .member("stop_from_v1_ft", r.stop_from_v1_ft)
      .member("stop_from_v1_s", r.stop_from_v1_s)
      .member("v1_to_vr_ft", r.v1_to_vr_ft)
      .member("v1_to_vr_s", r.v1_to_vr_s)
      .end_object();
  out.member("stall_iterations", r.stall_iterations)
      .member("status", milstol::to_string(r.status))
      .member("v1_kt", r.v1_kt)
      .member("vlof_kt", r.vlof_kt)
      .member("vmca_kt", r.vmca_kt)
      .member("vmcg_kt", r.vmcg_kt)
      .member("vr_kt", r.vr_kt)
      .member("vstall_kt", r.vstall_kt);
  write_warnings(out, r.warnings);
  runway.finish();
  return out.end_object().finish();
}

std::string result_text(const LandingResult& r, const HistoryOptions& history) {
  RunwayMembers runway(r);
  JsonText out(expected_bytes(r.history, history));
  out.begin_object()
      .member("air_distance_ft", r.air_distance_ft)
      .member("air_time_s", r.air_time_s)
      .member("approach_speed_factor", r.approach_speed_factor)
      .member("approach_speed_kt", r.approach_speed_kt);
  runway.write(out, "far25");
  out.member("glide_slope_deg", r.glide_slope_deg)
      .member("ground_distance_ft", r.ground_distance_ft)
      .member("ground_time_s", r.ground_time_s);
  write_history_member(out, r.history, history, landing_segment_names());
  out.key("obstacle")
      .begin_object()
      .member("alpha_deg", r.obstacle_alpha_deg)
      .member("climb_rate_available_fpm", r.climb_rate_available_obstacle_fpm)
      .end_object();
  runway.write(out, "runway");
  out.key("segments")
      .begin_object()
      .member("braking_distance_ft", r.braking_distance_ft)
      .member("braking_time_s", r.braking_time_s)
      .member("nosedown_distance_ft", r.nosedown_distance_ft)
      .member("nosedown_speed_kt", r.nosedown_speed_kt)
      .member("nosedown_time_s", r.nosedown_time_s)
      .end_object();
  out.member("stall_iterations", r.stall_iterations)
      .member("stall_speed_kt", r.stall_speed_kt)
      .member("status", milstol::to_string(r.status))
      .member("total_distance_ft", r.total_distance_ft)
      .member("total_time_s", r.total_time_s)
      .key("touchdown")
      .begin_object()
      .member("alpha_deg", r.touchdown_alpha_deg)
      .member("climb_rate_available_fpm", r.climb_rate_available_touchdown_fpm)
      .member("sink_rate_fpm", r.touchdown_sink_rate_fpm)
      .member("theta_deg", r.touchdown_theta_deg)
      .member("throttle", r.touchdown_throttle)
      .end_object();
  write_warnings(out, r.warnings);
  runway.finish();
  return out.end_object().finish();
}

json to_json(const TakeoffResult& r, const HistoryOptions& history) { return json::parse(result_text(r, history)); }
json to_json(const LandingResult& r, const HistoryOptions& history) { return json::parse(result_text(r, history)); }

}  // namespace milstol::api
