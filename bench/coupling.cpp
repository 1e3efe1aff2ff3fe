// `surfsph-bench coupling`: what the Eulerian side costs. The same case runs twice on the
// same machine, back to back: without coupling, and with the whole tank projected onto
// a grid at spacing dx at 100 Hz (u, w, p, vorticity) plus gauges every 0.1 m at 100 Hz.
// The first ratio is measured inside the coupled run (projection time over the solver's
// own time in that run), the second compares the two runs' wall times.
#include <cstdio>

#include "bench/bench.hpp"

namespace surfsph::bench {

int coupling(const CouplingOptions& o) {
  print_header("coupling");
  cases::CaseConfig plain = load_bench_case(o.case_file, o.dx, o.t_end);
  plain.coupling = {};
  cases::CaseConfig coupled = plain;
  coupling::GridConfig& g = coupled.coupling.grid;
  g.enabled = true;
  g.x_min = 0;
  g.x_max = plain.geometry.tank_length;
  g.z_min = plain.geometry.bed_min();
  g.z_max = plain.geometry.tank_height;
  g.spacing = plain.solver.dx;
  g.fields = o.fields;
  g.interval = o.interval;
  g.vti_interval = 0;
  coupled.coupling.gauges.interval = o.interval;
  coupled.coupling.gauges.z_top = plain.geometry.tank_height;
  for (double x = 0.1; x < plain.geometry.tank_length; x += 0.1) {
    char name[16];
    std::snprintf(name, sizeof name, "G%zu", coupled.coupling.gauges.gauges.size() + 1);
    coupled.coupling.gauges.gauges.push_back({name, x});
  }
  const grid::GridSpec spec = grid::GridSpec::covering(g.x_min, g.x_max, g.z_min, g.z_max, g.spacing);
  std::printf("# case %s, dx %.4g m, t_end %.4g s, %d threads; grid %d x %d = %zu nodes every %.4g s; %zu gauges\n",
              plain.name.c_str(), plain.solver.dx, plain.t_end, o.threads, spec.nx, spec.nz, spec.nodes(), o.interval,
              coupled.coupling.gauges.gauges.size());
  std::string fields;
  for (const auto& f : o.fields) fields += (fields.empty() ? "" : ",") + f;
  std::printf("# grid fields: %s\n", fields.c_str());
  const Run a = run_case(plain, o.threads);
  const Run b = run_case(coupled, o.threads);
  const app::RunResult& ra = a.result;
  const app::RunResult& rb = b.result;
  std::printf("%-10s %10s %8s %9s %12s %10s %10s %10s\n", "run", "particles", "steps", "wall_s", "evals_per_s", "samples",
              "proj_s", "proj/solver");
  std::printf("%-10s %10zu %8lld %9.2f %12.3e %10s %10s %10s\n", "plain", ra.fluid + ra.walls, static_cast<long long>(ra.steps),
              ra.wall_s, ra.force_evaluations_per_s(), "-", "-", "-");
  std::printf("%-10s %10zu %8lld %9.2f %12.3e %10lld %10.3f %9.2f%%\n", "coupled", rb.fluid + rb.walls,
              static_cast<long long>(rb.steps), rb.wall_s, rb.force_evaluations_per_s(), static_cast<long long>(rb.grid_samples),
              rb.coupling_wall_s, 100 * rb.coupling_fraction());
  const double per_sample_ms = rb.grid_samples ? 1e3 * rb.coupling_wall_s / (rb.grid_samples + rb.gauge_samples) : 0;
  std::printf("# projection %.2f ms per sample (grid and gauges together); coupled / plain wall time %.3f (same machine, "
              "back to back; noise of a few %% either way)\n",
              per_sample_ms, ra.wall_s > 0 ? rb.wall_s / ra.wall_s : 0);
  std::printf("# target (issue 3): projection at most 10 %% of the solver's time: %s\n",
              rb.coupling_fraction() <= 0.10 ? "PASS" : "FAIL");
  if (!ra.completed() || !rb.completed()) {
    std::fprintf(stderr, "error: a run did not complete: %s / %s\n", ra.status.c_str(), rb.status.c_str());
    return 1;
  }
  return 0;
}

}  // namespace surfsph::bench
