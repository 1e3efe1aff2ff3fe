// surfsph: the command-line program.
//   surfsph run CASE.toml [--out DIR] [--threads N]
//   surfsph check CASE.toml
//   surfsph export gauges RUN --csv [--out DIR]
// Exit codes: 0 success, 2 bad input (case file, options), 1 failure during a run.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/case_run.hpp"
#include "app/command_line.hpp"
#include "app/export_gauges.hpp"
#include "cases/case_config.hpp"

using namespace surfsph;

namespace {

// The one piece of process-wide state: set by SIGINT/SIGTERM, polled by the run loop.
volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

int cmd_check(const std::string& file) {
  const cases::CaseConfig c = cases::load_case(file);
  const app::CaseEstimate e = app::estimate(c);
  std::printf("case %s (%s): valid\n", c.name.c_str(), file.c_str());
  if (!c.description.empty()) std::printf("  %s\n", c.description.c_str());
  std::printf("  particles      %zu fluid + %zu wall = %zu\n", e.fluid, e.walls, e.fluid + e.walls);
  std::printf("  dx             %.6g m, h = %.6g m (h/dx = %.4g), kernel support %.6g m\n", c.solver.dx, e.h, e.h / c.solver.dx, 2 * e.h);
  std::printf("  c0             %.6g m/s\n", e.c0);
  std::printf("  time step      %.4g s at rest (CFL %.3g; the variable step shrinks as the flow speeds up)\n", e.dt, c.solver.cfl);
  char settle[64] = "";
  if (c.settle > 0) std::snprintf(settle, sizeof settle, " after settling %.3g s", c.settle);
  std::printf("  cost           >= %.4g steps to t_end = %.4g s%s, %.4g force evaluations\n", e.steps, c.t_end, settle,
              e.force_evaluations);
  const double rate = 4.5e6;  // force evaluations per second on 2 cores, as bench/ measures (README)
  std::printf("                 about %.3g s of wall time at %.1e force evaluations/s (2 cores)\n", e.force_evaluations / rate, rate);
  const coupling::CouplingConfig& cc = c.coupling;
  if (cc.grid.enabled) {
    const grid::GridSpec g = grid::GridSpec::covering(cc.grid.x_min, cc.grid.x_max, cc.grid.z_min, cc.grid.z_max, cc.grid.spacing);
    std::string fields;
    for (const auto& f : cc.grid.fields) fields += (fields.empty() ? "" : ", ") + f;
    std::printf("  grid           %d x %d = %zu nodes at %.4g m (%s); grid.h5 every %.4g s, .vti every %.4g s (0: none)\n", g.nx, g.nz,
                g.nodes(), g.spacing, fields.c_str(), cc.grid.interval, cc.grid.vti_interval);
  }
  if (!cc.gauges.gauges.empty())
    std::printf("  gauges         %zu, every %.4g s, columns up to z = %.4g m\n", cc.gauges.gauges.size(), cc.gauges.interval, cc.gauges.z_top);
  return 0;
}

int cmd_run(const std::string& file, std::string out, int threads) {
  cases::CaseConfig c = cases::load_case(file);  // throws before anything is written
  if (out.empty()) out = (std::filesystem::path("runs") / c.name).string();
  if (threads < 0) throw cases::CaseError("--threads: must be >= 0");
  app::RunOptions opt{out, threads, true, &stop_requested};
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::fprintf(stderr, "[surfsph] running %s -> %s\n", c.name.c_str(), out.c_str());
  app::CaseRun run(std::move(c), opt);
  const app::RunResult r = run.run();
  std::printf("%s: %lld steps in %.2f s (%.3g force evaluations/s, %d threads), mass drift %.2e, energy drift %.3e, %zu particles lost\n",
              r.status.c_str(), static_cast<long long>(r.steps), r.wall_s, r.force_evaluations_per_s(), r.threads, r.mass_drift,
              r.energy_drift, r.lost);
  std::string listing;
  for (const char* f : {"summary.json", "particles.pvd", "grid.pvd", "gauges.h5", "grid.h5", "diagnostics.csv", "front.csv"})
    if (std::filesystem::exists(std::filesystem::path(out) / f)) listing += (listing.empty() ? "" : ", ") + std::string(f);
  std::printf("outputs in %s (%s)\n", std::filesystem::absolute(out).c_str(), listing.c_str());
  if (r.status == "interrupted") {
    std::fprintf(stderr, "[surfsph] interrupted at t = %.6g s: outputs so far are kept\n", run.simulation().time());
    return 130;
  }
  if (!r.completed()) {
    std::fprintf(stderr, "error: %s\n", r.status.c_str());
    return 1;
  }
  return 0;
}

int cmd_export_gauges(const std::string& run_dir, bool csv, const std::string& out) {
  if (!csv) throw cases::CaseError("export gauges: choose a format (--csv)");
  if (!std::filesystem::exists(std::filesystem::path(run_dir) / "gauges.h5"))
    throw cases::CaseError(run_dir + ": no gauges.h5 (is it a run folder, and does its case have [gauges] points?)");
  const auto files = app::export_gauges_csv(run_dir, out);
  for (const auto& f : files) std::printf("%s\n", f.c_str());
  std::fprintf(stderr, "[surfsph] %zu gauge files written\n", files.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"surfsph: 2-D SPH of waves breaking on beaches, with Eulerian surf-zone statistics"};
  cli.require_subcommand(1);
  std::string run_file, check_file, out;
  int threads = 0;
  CLI::App* run = cli.add_subcommand("run", "Run a case file");
  run->add_option("case", run_file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out,-o", out, "Output folder (default: runs/<case name>)");
  run->add_option("--threads,-j", threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  CLI::App* check = cli.add_subcommand("check", "Validate a case file and print its size and expected cost");
  check->add_option("case", check_file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  CLI::App* exp = cli.add_subcommand("export", "Export a run's outputs to other formats");
  exp->require_subcommand(1);
  CLI::App* exp_gauges = exp->add_subcommand("gauges", "The gauge series (gauges.h5) as CSV, one file per gauge");
  std::string export_run, export_out;
  bool export_csv = false;
  exp_gauges->add_option("run", export_run, "Run folder (holding gauges.h5)")->required()->check(CLI::ExistingDirectory);
  exp_gauges->add_flag("--csv", export_csv, "Write CSV");
  exp_gauges->add_option("--out,-o", export_out, "Folder for the CSV files (default: RUN/gauges_csv)");
  return app::run_command_line(cli, argc, argv, [&] {
    if (*check) return cmd_check(check_file);
    if (*exp_gauges) return cmd_export_gauges(export_run, export_csv, export_out);
    return cmd_run(run_file, out, threads);
  });
}
