// surfsph-bench busy (issue 25 §2): a run's wall time alone and beside one CPU-bound
// process that the benchmark starts and stops itself (a busy loop in a child process), at
// each fixed thread count and with the thread tuner (app/thread_tuner.hpp). Rounds are
// interleaved (alone, busy, alone, ...) so that a change in the machine's own load shows
// as scatter between rounds rather than as a difference between the variants.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <thread>

#include "bench/bench.hpp"

namespace surfsph::bench {

namespace {

// A child process spinning on one core until it is killed.
class BusyLoop {
 public:
  BusyLoop() {
    pid_ = fork();
    if (pid_ == 0) {
      volatile unsigned long x = 0;
      for (;;) x = x + 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let it take its core
  }
  ~BusyLoop() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  BusyLoop(const BusyLoop&) = delete;
  BusyLoop& operator=(const BusyLoop&) = delete;

 private:
  pid_t pid_ = -1;
};

struct Variant {
  std::string name;
  int threads;
  bool tune;
};

}  // namespace

int busy(const BusyOptions& o) {
  print_header("busy");
  const cases::CaseConfig c = load_bench_case(o.case_file, o.dx, o.t_end, o.sets);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int max_threads = o.threads > 0 ? o.threads : int(hw);
  std::vector<Variant> variants;
  for (int n = max_threads; n >= 1; n /= 2) {
    variants.push_back({std::to_string(n) + (n == 1 ? " thread" : " threads"), n, false});
    if (n == 1) break;
  }
  variants.push_back({"tuned (" + std::to_string(max_threads) + " at most)", max_threads, true});
  const app::CaseEstimate e = app::estimate(c);
  std::printf("# case %s, dx %.4g m, %zu particles, t_end %.3g s; %d rounds, each variant alone and beside one busy loop\n",
              c.name.c_str(), c.solver.dx, e.fluid + e.walls, c.t_end, o.rounds);
  std::map<std::pair<bool, std::string>, std::vector<double>> wall;
  std::map<std::string, std::string> tuner_note;
  for (int round = 0; round < o.rounds; ++round)
    for (const bool loaded : {false, true})
      for (const Variant& v : variants) {
        std::optional<BusyLoop> loop;
        if (loaded) loop.emplace();
        app::CaseRun run(c, app::RunOptions{.threads = v.threads, .tune_threads = v.tune, .progress = false});
        const app::RunResult r = run.run();
        loop.reset();
        if (!r.completed()) {
          std::fprintf(stderr, "surfsph-bench busy: %s %s: %s\n", v.name.c_str(), loaded ? "busy" : "alone", r.status.c_str());
          return 1;
        }
        wall[{loaded, v.name}].push_back(r.wall_s);
        std::string note;
        for (std::size_t i = 0; i < r.thread_counts.size(); ++i) {
          char b[64];
          std::snprintf(b, sizeof b, "%s%d: %.1f s", i ? ", " : "", r.thread_counts[i], r.thread_wall_s[i]);
          note += b;
        }
        std::printf("  round %d %-6s %-22s %8.2f s%s%s%s\n", round + 1, loaded ? "busy" : "alone", v.name.c_str(), r.wall_s,
                    note.empty() ? "" : "  (", note.c_str(), note.empty() ? "" : ")");
        std::fflush(stdout);
      }
  std::printf("\n%-7s %-22s %10s %10s %12s\n", "load", "variant", "median_s", "min_s", "vs_best");
  for (const bool loaded : {false, true}) {
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    };
    double best = 1e300;
    for (const Variant& v : variants)
      if (!v.tune) best = std::min(best, median(wall[{loaded, v.name}]));
    for (const Variant& v : variants) {
      const auto& w = wall[{loaded, v.name}];
      std::printf("%-7s %-22s %10.2f %10.2f %11.2fx\n", loaded ? "busy" : "alone", v.name.c_str(), median(w),
                  *std::min_element(w.begin(), w.end()), median(w) / best);
    }
  }
  std::printf("# vs_best: the median over the best fixed thread count's median under the same load "
              "(the target: the tuned run within 1.3x of it, alone and busy)\n");
  return 0;
}

}  // namespace surfsph::bench
