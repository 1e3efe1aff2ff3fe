// The thread tuner (app/thread_tuner.hpp): it keeps the fastest count on synthetic step
// times, tries again when the steps slow down, and a tuned run gives the particles a
// fixed-count run gives, bit for bit.
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "app/case_run.hpp"
#include "app/thread_tuner.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {

// Steps of `per_step(threads)` seconds each for `seconds` of wall time from `clock`; returns
// the wall time spent at each count.
std::map<int, double> drive(app::ThreadTuner& t, double& clock, double seconds, const std::function<double(int)>& per_step) {
  std::map<int, double> at;
  const double end = clock + seconds;
  int n = t.after_step(clock);
  while (clock < end) {
    const double dt = per_step(n);
    clock += dt;
    at[n] += dt;
    n = t.after_step(clock);
  }
  return at;
}

}  // namespace

TEST(ThreadTuner, CandidatesHalveDownToOne) {
  EXPECT_EQ(app::ThreadTuner(8).candidates(), (std::vector<int>{8, 4, 2, 1}));
  EXPECT_EQ(app::ThreadTuner(3).candidates(), (std::vector<int>{3, 1}));
  EXPECT_EQ(app::ThreadTuner(1).candidates(), (std::vector<int>{1}));
}

// Alone, 2 threads take 0.55 of a 1-thread step; busy, a 2-thread step takes 20 times a
// 1-thread one. The tuner spends nearly all its time at the faster count in each phase,
// and leaves the 2 threads within a few steps once the load arrives.
TEST(ThreadTuner, KeepsTheFastestAndFollowsTheLoad) {
  app::ThreadTuner t(2, 0.4, 30.0);
  double clock = 100.0;
  const auto alone = drive(t, clock, 120.0, [](int n) { return n == 2 ? 0.0055 : 0.01; });
  EXPECT_GT(alone.at(2), 0.97 * 120.0);
  EXPECT_GE(t.trials(), 4);  // every 30 s
  const auto busy = drive(t, clock, 120.0, [](int n) { return n == 2 ? 0.2 : 0.01; });
  EXPECT_GT(busy.at(1), 0.9 * 120.0);
  // the 1-thread time it would have taken against what it took
  const double steps_1 = busy.at(1) / 0.01 + busy.at(2) / 0.2;
  EXPECT_LT(120.0 / (steps_1 * 0.01), 1.1);
  const auto again = drive(t, clock, 120.0, [](int n) { return n == 2 ? 0.0055 : 0.01; });
  EXPECT_GT(again.at(2), 0.9 * 120.0);  // the load went: back to 2 threads at the next trial
}

// A tuned 2-thread run switches between 1 and 2 threads and ends on the particles of a
// 1-thread run.
TEST(ThreadTuner, TunedRunIsBitIdenticalToAFixedOne) {
  cases::CaseConfig c = surfsph::testing::load_project_case("dambreak_lobovsky.toml", {"sph.dx=0.02", "time.t_end=0.3"});
  c.output.particles = false;
  auto run = [&](int threads, bool tune) {
    auto r = std::make_unique<app::CaseRun>(c, app::RunOptions{.threads = threads, .tune_threads = tune, .progress = false});
    const app::RunResult res = r->run();
    EXPECT_TRUE(res.completed()) << res.status;
    return std::make_pair(std::move(r), res);
  };
  const auto [fixed, rf] = run(1, false);
  const auto [tuned, rt] = run(2, true);
  ASSERT_EQ(rt.thread_counts, (std::vector<int>{2, 1}));
  EXPECT_GT(rt.thread_wall_s[0], 0.0);
  EXPECT_GT(rt.thread_wall_s[1], 0.0);  // both counts ran
  EXPECT_EQ(rf.thread_counts.size(), 0u);
  const sph::Particles &a = fixed->simulation().particles(), &b = tuned->simulation().particles();
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(rf.steps, rt.steps);
}
