// `surfsph-bench still-tank`: water at rest must stay at rest. Four criteria from the
// case file's comment: bed pressure within 2 % of rho0 g d, largest speed below 2 % of
// sqrt(g d), kinetic energy not growing, no particle leaving the tank. A report: the exit
// code is 0 whatever the verdicts.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/bench.hpp"

namespace surfsph::bench {

namespace {

}  // namespace

StillStats still_stats(const app::RunResult& r, double rho0, double g, double d) {
  StillStats s;
  const std::vector<app::DiagnosticsRow>& rows = r.diagnostics;
  if (rows.empty()) return s;
  s.ke_start = rows.front().d.kinetic;
  s.p_bed_start = rows.front().p_bed / (rho0 * g * d);
  s.p_bed_end = rows.back().p_bed / (rho0 * g * d);
  // halves by time, not by row count, so that an uneven last interval does not shift them
  const double t_half = 0.5 * rows.back().t;
  double sum1 = 0, sum2 = 0;
  std::size_t n1 = 0, n2 = 0;
  for (const app::DiagnosticsRow& row : rows) {
    s.p_bed_err = std::max(s.p_bed_err, std::abs(row.p_bed / (rho0 * g * d) - 1));
    s.speed = std::max(s.speed, row.d.u_max / std::sqrt(g * d));
    s.ke_max = std::max(s.ke_max, row.d.kinetic);
    s.outside = std::max(s.outside, row.outside_tank);
    if (row.t <= t_half) { sum1 += row.d.kinetic; ++n1; } else { sum2 += row.d.kinetic; ++n2; }
  }
  s.ke_first = n1 ? sum1 / n1 : 0;
  s.ke_second = n2 ? sum2 / n2 : 0;
  s.outside = std::max(s.outside, r.outside_tank_max);
  s.lost = r.lost;
  return s;
}

namespace {

const char* verdict(bool pass) { return pass ? "PASS" : "FAIL"; }

}  // namespace

int still_tank(const StillTankOptions& o) {
  print_header("still-tank");
  const cases::CaseConfig c = load_bench_case(o.case_file, o.dx, o.t_end, o.sets);
  const double d = first_column(c).height, rho0 = c.solver.rho0, g = c.solver.g;
  std::printf("# case %s, dx %.4g m, t_end %.4g s, depth d = %.4g m, diagnostics every %.4g s\n", c.name.c_str(),
              c.solver.dx, c.t_end, d, c.output.diagnostics_interval);
  for (const std::string& k : o.sets) std::printf("# --set %s\n", k.c_str());
  const Run run = run_case(c, o.threads);
  const app::RunResult& r = run.result;
  const StillStats s = still_stats(r, rho0, g, d);

  std::printf("scheme            %s\n", run.scheme.c_str());
  std::printf("particles         %zu (%zu fluid), %lld steps, %d threads, wall %.2f s, %.3e force evaluations/s\n",
              r.particles, r.fluid, static_cast<long long>(r.steps), r.threads, r.wall_s, r.force_evaluations_per_s());
  std::printf("diagnostics rows  %zu\n", r.diagnostics.size());
  std::printf("bed pressure      p_bed/(rho0 g d) = %.4f at the start, %.4f at the last row\n", s.p_bed_start,
              s.p_bed_end);
  std::printf("kinetic energy    start %.4e, max %.4e, mean first half %.4e, mean second half %.4e J/m\n", s.ke_start,
              s.ke_max, s.ke_first, s.ke_second);
  std::printf("%-34s %12s %12s  %s\n", "criterion", "value", "limit", "verdict");
  std::printf("%-34s %12.4e %12.4e  %s\n", "max |p_bed/(rho0 g d) - 1|", s.p_bed_err, 0.02, verdict(s.p_bed_err <= 0.02));
  std::printf("%-34s %12.4e %12.4e  %s\n", "max u_max / sqrt(g d)", s.speed, 0.02, verdict(s.speed < 0.02));
  std::printf("%-34s %12.4e %12.4e  %s\n", "KE mean 2nd half (<= 1st half)", s.ke_second, s.ke_first,
              verdict(s.ke_second <= s.ke_first));
  std::printf("%-34s %12zu %12d  %s\n", "max fluid outside tank + lost", s.outside + s.lost, 0,
              verdict(s.outside == 0 && s.lost == 0));
  std::printf("(fluid outside tank max %zu, lost %zu)\n", s.outside, s.lost);
  return 0;
}

}  // namespace surfsph::bench
