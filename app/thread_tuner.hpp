#pragma once
// The thread count of a run, chosen while it runs. Results do not depend on it (every sum
// is gathered in a fixed order: tests/test_conservation.cpp), so a run may switch at any
// step. On a busy machine a thread that the system deschedules makes every barrier of a
// step wait for its next time slice, and a 2-thread run can take many times as long as a
// 1-thread one; alone, all threads are fastest. The tuner times the steps at each candidate
// count in turn (a trial), keeps the fastest, and tries again every `retry_s` of wall time,
// or at once when the steps turn twice as slow as the trial found them.
#include <vector>

namespace surfsph::app {

class ThreadTuner {
 public:
  // Candidates: max_threads, then halved down to 1. trial_s: wall time per candidate (and at
  // least 3 steps): short, since a collapsed step is many times slower, not a few per cent.
  explicit ThreadTuner(int max_threads, double trial_s = 0.05, double retry_s = 30.0);
  // After a step that ended at wall time `now` (s): the thread count for the next steps.
  int after_step(double now);
  int threads() const { return candidates_[current_]; }
  // Wall seconds spent at each candidate count so far (for the summary).
  const std::vector<int>& candidates() const { return candidates_; }
  const std::vector<double>& wall_at() const { return wall_at_; }
  int trials() const { return trials_; }

 private:
  void start_trial(double now);
  std::vector<int> candidates_;
  std::vector<double> wall_at_, per_step_;
  double trial_s_, retry_s_;
  bool in_trial_ = false;
  int current_ = 0, best_ = 0, trials_ = 0;
  double last_ = -1, window_t0_ = 0, window_wall_ = 0;
  long window_steps_ = 0;
  double exploit_t0_ = 0;
};

}  // namespace surfsph::app
