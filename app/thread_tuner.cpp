#include "app/thread_tuner.hpp"

#include <algorithm>

namespace surfsph::app {

ThreadTuner::ThreadTuner(int max_threads, double trial_s, double retry_s) : trial_s_(trial_s), retry_s_(retry_s) {
  for (int n = std::max(1, max_threads); n >= 1; n /= 2) {
    candidates_.push_back(n);
    if (n == 1) break;
  }
  wall_at_.assign(candidates_.size(), 0.0);
  per_step_.assign(candidates_.size(), 0.0);
}

void ThreadTuner::start_trial(double now) {
  in_trial_ = true;
  ++trials_;
  current_ = 0;
  window_t0_ = now;
  window_wall_ = 0;
  window_steps_ = 0;
}

int ThreadTuner::after_step(double now) {
  if (candidates_.size() == 1) return threads();
  if (last_ < 0) {  // the first step: it set things up, it says nothing about threads
    last_ = now;
    start_trial(now);
    return threads();
  }
  const double step_wall = now - last_;
  last_ = now;
  wall_at_[current_] += step_wall;
  window_wall_ += step_wall;
  ++window_steps_;
  if (in_trial_) {
    if (now - window_t0_ < trial_s_ || window_steps_ < 3) return threads();
    per_step_[current_] = window_wall_ / double(window_steps_);
    window_t0_ = now;
    window_wall_ = 0;
    window_steps_ = 0;
    if (current_ + 1 < int(candidates_.size())) {
      ++current_;
      return threads();
    }
    // the fastest; more threads where they are within 5 % (they scale better when the load goes)
    best_ = 0;
    for (int i = 1; i < int(candidates_.size()); ++i)
      if (per_step_[i] < 0.95 * per_step_[best_]) best_ = i;
    current_ = best_;
    in_trial_ = false;
    exploit_t0_ = now;
    return threads();
  }
  // a window of trial length: try again when the steps are twice as slow as the trial found
  if (now - window_t0_ >= trial_s_ && window_steps_ >= 3) {
    const double per_step = window_wall_ / double(window_steps_);
    window_t0_ = now;
    window_wall_ = 0;
    window_steps_ = 0;
    if (per_step > 2.0 * per_step_[best_] || now - exploit_t0_ >= retry_s_) start_trial(now);
  }
  return threads();
}

}  // namespace surfsph::app
