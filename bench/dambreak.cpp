// `surfsph-bench dambreak`: speed (force evaluations per second) and accuracy (surge front
// against Lobovsky et al. 2014) of the dam break at several resolutions and thread counts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "bench/bench.hpp"

namespace surfsph::bench {

namespace {

// Dimensionless scales of the dam break: T = t sqrt(g/H), X = (x_front - L)/H.
struct Scales {
  double H, L, g;
};

analysis::Series to_dimensionless(const analysis::Series& front, const Scales& s) {
  return analysis::rescaled(front, std::sqrt(s.g / s.H), s.L, s.H);
}

// The measured front, or nothing (with a warning) when the file is missing: the speed
// figures are still worth printing.
std::optional<analysis::Series> load_reference(const std::string& file) {
  try {
    return analysis::read_csv_series(find_file(file));
  } catch (const std::exception& e) {
    std::printf("# no reference front (%s): front errors are not computed\n", e.what());
    return std::nullopt;
  }
}

// Simulated time of one run: the requested one, shortened where the estimated cost
// exceeds the budget so that the finest resolution does not take hours.
double capped_t_end(cases::CaseConfig c, double max_evals) {
  if (max_evals <= 0) return c.t_end;
  const app::CaseEstimate e = app::estimate(c);
  return e.force_evaluations > max_evals ? c.t_end * max_evals / e.force_evaluations : c.t_end;
}

struct Row {
  double dx = 0, t_end = 0;  // t_end: the simulated time asked for (the run ends within one step of it)
  int threads = 0;
  app::RunResult r;
};

void print_table_head() {
  std::printf("%9s %9s %8s %8s %6s %7s %3s %8s %10s %9s %4s %8s %8s %8s\n", "dx_m", "particles", "fluid",
              "t_end_s", "T_end", "steps", "thr", "wall_s", "fev_per_s", "front_rms", "pts", "X(T=1)", "X(T=1.5)",
              "X(T=2)");
}

// X_sim at T when the run got there, "-" otherwise.
void print_x_at(const analysis::Series& sim, double T) {
  if (sim.size() > 0 && sim.t.back() >= T - 1e-9)
    std::printf(" %8.4f", analysis::interpolate(sim, T));
  else
    std::printf(" %8s", "-");
}

void print_row(const Row& row, const Scales& s, const std::optional<analysis::Series>& ref) {
  const app::RunResult& r = row.r;
  const analysis::Series sim = to_dimensionless(r.front, s);
  const double T_reached = sim.size() ? sim.t.back() : 0.0;  // the last front sample
  std::printf("%9.6f %9zu %8zu %8.4f %6.3f %7lld %3d %8.2f %10.3e", row.dx, r.particles, r.fluid, row.t_end,
              row.t_end * std::sqrt(s.g / s.H),
              static_cast<long long>(r.steps), r.threads, r.wall_s, r.force_evaluations_per_s());
  // the measured curve is compared up to T = 2.5 (the case's t_end reaches T = 2.57)
  const analysis::Misfit m = ref ? analysis::rms_misfit(*ref, sim, std::min(2.5, T_reached)) : analysis::Misfit{};
  if (m.points > 0)
    std::printf(" %9.4f %4zu", m.rms, m.points);
  else
    std::printf(" %9s %4s", "-", "-");
  for (double T : {1.0, 1.5, 2.0}) print_x_at(sim, T);
  std::printf("\n");
  std::fflush(stdout);  // long runs: each line shows as soon as it is known
}

// Speed-up of every thread count over the smallest one run at the same resolution.
void print_speedups(const std::vector<Row>& rows, const std::vector<double>& dxs) {
  std::printf("\nspeed-up (force evaluations per second relative to the fewest threads, same invocation):\n");
  for (double dx : dxs) {
    const Row* base = nullptr;
    for (const Row& row : rows)
      if (row.dx == dx && (!base || row.threads < base->threads)) base = &row;
    if (!base || base->r.force_evaluations_per_s() <= 0) continue;
    for (const Row& row : rows) {
      if (row.dx != dx || &row == base) continue;
      std::printf("  dx %.6f m (%zu particles): %d threads / %d thread%s = %.2f\n", dx, row.r.particles, row.threads,
                  base->threads, base->threads == 1 ? "" : "s",
                  row.r.force_evaluations_per_s() / base->r.force_evaluations_per_s());
    }
  }
}

}  // namespace

int dambreak(const DambreakOptions& o) {
  print_header("dambreak");
  const double t_end = o.quick ? 0.02 : o.t_end;
  const cases::CaseConfig base = load_bench_case(o.case_file, 0, t_end, o.sets);
  const Column col = first_column(base);
  const Scales scales{col.height, col.length, base.solver.g};
  std::printf("# case %s (%s), t_end %.4g s, H = %.4g m, L = %.4g m; front error: RMS of X_sim - X_exp over the "
              "measured points with T <= min(2.5, T_end)\n",
              base.name.c_str(), base.file.c_str(), base.t_end, scales.H, scales.L);
  for (const std::string& k : o.sets) std::printf("# --set %s\n", k.c_str());
  const std::optional<analysis::Series> ref = load_reference(o.reference);
  if (base.output.front_interval <= 0) std::printf("# the case records no front (front_interval = 0)\n");
  print_table_head();

  std::vector<Row> rows;
  for (double dx : o.dx) {
    cases::CaseConfig c = load_bench_case(o.case_file, dx, t_end, o.sets);
    // one t_end per resolution: its thread counts compare like with like
    const double t_run = capped_t_end(c, o.max_evals);
    if (t_run < c.t_end)
      std::printf("# dx %.6f m: t_end cut from %.4g s to %.4g s (the estimated cost exceeds --max-evals %.3g; 0: no cut)\n",
                  dx, c.t_end, t_run, o.max_evals);
    c.t_end = t_run;
    for (int threads : o.threads) {
      rows.push_back({dx, c.t_end, threads, run_case(c, threads).result});
      print_row(rows.back(), scales, ref);
    }
  }
  if (o.threads.size() > 1) print_speedups(rows, o.dx);
  return 0;
}

}  // namespace surfsph::bench
