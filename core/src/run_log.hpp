#pragma once
// What a run reports as it goes: warnings with codes, the time history (only
// when asked for), and the caps and deadline that end a wandering run.
#include <chrono>
#include <string>
#include <vector>

#include "flight_state.hpp"
#include "milstol/results.hpp"
#include "milstol/solver.hpp"

namespace milstol::detail {

class RunLog {
 public:
  RunLog(const SolveOptions& options, std::vector<Warning>& warnings, std::vector<HistoryRow>& history)
      : options_(options), warnings_(warnings), history_(history) {}

  void warn(const char* code, Severity severity, std::string message) {
    warnings_.push_back(Warning{code, severity, std::move(message)});
  }
  // Once per run for a code (a search that meets the same case many times).
  void warn_once(const char* code, Severity severity, std::string message) {
    for (const Warning& w : warnings_)
      if (w.code == code) return;
    warn(code, severity, std::move(message));
  }
  void row(const Model& m, const FlightState& s, int segment, bool integration_step = false);
  void set_iteration(int iteration) { iteration_ = iteration; }
  size_t row_count() const { return history_.size(); }
  std::vector<HistoryRow> rows_since(size_t first) const {
    return first < history_.size() ? std::vector<HistoryRow>(history_.begin() + static_cast<long>(first), history_.end())
                                   : std::vector<HistoryRow>{};
  }
  // Appends rows computed earlier, as the current iteration's.
  void replay(const std::vector<HistoryRow>& rows) {
    if (!options_.record_history) return;
    for (HistoryRow r : rows) {
      if (history_.size() >= options_.limits.max_history_rows) return;
      r.iteration = iteration_;
      history_.push_back(r);
    }
  }

  // Counts one integration step of the current segment; false once the
  // segment's step cap or the deadline is passed.
  bool count_step();
  void start_segment() { steps_in_segment_ = 0; }
  bool past_deadline() const {
    return options_.deadline && std::chrono::steady_clock::now() > *options_.deadline;
  }
  bool deadline_hit() const { return deadline_hit_; }
  const SolverLimits& limits() const { return options_.limits; }

 private:
  const SolveOptions& options_;
  std::vector<Warning>& warnings_;
  std::vector<HistoryRow>& history_;
  int iteration_ = 0;
  int steps_in_segment_ = 0;
  bool deadline_hit_ = false;
  bool history_truncated_ = false;
};

std::string format_fixed(double value, int decimals);

}  // namespace milstol::detail
