// surfsph: the command-line program.
//   surfsph run CASE.toml [--out DIR] [--threads N] [--set K=V ...] [--restart RUN]
//   surfsph check CASE.toml
//   surfsph export gauges RUN --csv [--out DIR]
//   surfsph render RUN [--what particles|grid] [--field F] [--t T | --from T0 --to T1 | --all] ...
//   surfsph plot gauges RUN [--gauges LIST] [--quantity eta|U]
//   surfsph waves RUN [--warmup N] [--period T] [--out DIR]
//   surfsph scales CASE.toml [--zones X_MID,X_INNER]
//   surfsph turbulence RUN [--warmup N] [--periods N] [--gauges LIST] [--bins B] [--band F0,F1] [--out DIR]
//   surfsph plot table FILE.csv --x COL --y LIST [--log-x] [--log-y] [--slopes LIST] [--vertical]
//   surfsph bench [--quick] [--out DIR] [--threads N] [--only LIST] [--no-png] [--replot]
// Exit codes: 0 success, 2 bad input (case file, options), 1 failure during a run.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/case_run.hpp"
#include "app/command_line.hpp"
#include "app/export_gauges.hpp"
#include "app/plot_command.hpp"
#include "app/render_command.hpp"
#include "app/report_format.hpp"
#include "app/scales_command.hpp"
#include "app/turbulence_command.hpp"
#include "app/waves_command.hpp"
#include "bench/bench.hpp"
#include "cases/case_config.hpp"
#include "cases/geometry.hpp"
#include "sph/piston_wavemaker.hpp"

using namespace surfsph;

namespace {

// The one piece of process-wide state: set by SIGINT/SIGTERM, polled by the run loop.
volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

int cmd_check(const std::string& file, const std::vector<std::string>& sets) {
  const cases::CaseConfig c = cases::load_case(file, sets);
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
  std::printf("                 about %.3g s of wall time at %.2g force evaluations/s (2 cores, this scheme)\n", e.wall_s, e.rate);
  for (const std::string& w : cases::lattice_warnings(c)) std::printf("  warning        %s\n", w.c_str());
  for (const std::string& w : cases::wall_warnings(c)) std::printf("  warning        %s\n", w.c_str());
  if (c.wavemaker.enabled && c.wavemaker.spectrum == cases::WaveSpectrum::jonswap) {
    const cases::WavemakerConfig& w = c.wavemaker;
    const sph::JonswapSea& sea = w.sea;
    const sph::JonswapComponents jc = sph::jonswap_components(sea);
    const sph::PistonMotion m = cases::paddle_motion(w, c.solver.g);
    double x2 = 0;
    for (const sph::PistonComponent& p : m.components) x2 += 0.5 * p.amplitude * p.amplitude;
    const double k = sph::wavenumber(sea.tp, w.depth, c.solver.g);
    std::printf("  wavemaker      piston, JONSWAP sea Hm0 = %.4g m, Tp = %.4g s, gamma = %.3g (DNV normalisation), d = %.4g m: kp d = %.4g, Lp = %.4g m\n",
                sea.hm0, sea.tp, sea.gamma, w.depth, k * w.depth, 2 * M_PI / k);
    std::printf("                 %d components over %.4g-%.4g Hz (df = %.3g Hz: repeats after %.4g s), random phases, seed %llu; amplitudes x %.4g to put the band's m0 at (Hm0/4)^2\n",
                sea.components, sea.f_min_factor / sea.tp, sea.f_max_factor / sea.tp, jc.df, 1 / jc.df,
                static_cast<unsigned long long>(sea.seed), jc.scale);
    std::printf("                 first order; paddle rms excursion %.4g m, bound %.4g m (sum of the strokes); ramp over %.3g Tp\n", std::sqrt(x2),
                m.max_excursion(), w.ramp_periods);
    std::printf("                 Ursell number Hm0 Lp^2/d^3 = %.3g (second-order Stokes theory holds below 26.3)\n", w.ursell);
  } else if (c.wavemaker.enabled) {
    const cases::WavemakerConfig& w = c.wavemaker;
    const double k = sph::wavenumber(w.period, w.depth, c.solver.g);
    const sph::PistonMotion m = cases::paddle_motion(w, c.solver.g);
    std::printf("  wavemaker      piston, T = %.4g s, d = %.4g m: k = %.4g 1/m, kd = %.4g, L = %.4g m, H/S = %.4g\n", w.period, w.depth,
                k, k * w.depth, 2 * M_PI / k, sph::piston_transfer(k * w.depth));
    std::printf("                 H = %.4g m, stroke S = %.4g m%s, ramp over %.3g periods\n", w.height, w.stroke,
                w.second_order ? (", Madsen second-order amplitude " + std::to_string(m.components[1].amplitude) + " m").c_str() : " (first order)",
                w.ramp_periods);
    std::printf("                 Ursell number H L^2/d^3 = %.3g (second-order Stokes theory holds below 26.3)\n", w.ursell);
    if (w.absorption)
      std::printf("                 active absorption: gauge %.3g m in front of the paddle, filter %.3g s, drift %.3g s, "
                  "correction within +-%.3g m, updated every %.3g s\n",
                  w.absorption_gauge, w.absorption_filter_time, w.absorption_drift_time, w.absorption_max_offset, w.absorption_interval);
  }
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
  if (!c.probes.probes.empty()) {
    std::string where;
    for (const auto& p : c.probes.probes) where += (where.empty() ? "" : ", ") + p.name + " (" + app::csv_number(p.x) + ", " + app::csv_number(p.z) + ")";
    // a step longer than the interval samples every step
    std::printf("  probes         %zu pressure probes, every %.4g s (at most every step: %.3g s at rest) to pressure.csv: %s\n",
                c.probes.probes.size(), c.probes.interval, app::estimate_dt(c), where.c_str());
  }
  if (c.turbulence.grid) {
    const grid::GridSpec g = grid::GridSpec::covering(cc.grid.x_min, cc.grid.x_max, cc.grid.z_min, cc.grid.z_max, cc.grid.spacing);
    std::printf("  turbulence     phase statistics on the grid: T = %.4g s, %d bins (a grid sample every %.4g s) from t = %.4g s, "
                "%.3g MB of sums\n", c.turbulence.period, c.turbulence.bins, c.turbulence.period / c.turbulence.bins, c.turbulence.start,
                double(g.nodes()) * c.turbulence.bins * 56 / 1e6);
  }
  std::string when;
  char part[64];
  if (c.checkpoint.interval_minutes > 0) std::snprintf(part, sizeof part, "every %.4g min", c.checkpoint.interval_minutes), when += part;
  if (c.checkpoint.interval_steps > 0)
    std::snprintf(part, sizeof part, "%severy %ld steps", when.empty() ? "" : " and ", c.checkpoint.interval_steps), when += part;
  std::printf("  checkpoints    %s%sat the end; guards: lost fluid > %.3g, dt < %.3g of the resting step\n", when.c_str(),
              when.empty() ? "" : " and ", c.guard.max_lost_fraction, c.guard.dt_floor);
  return 0;
}

// `surfsph run CASE --restart RUN`: the newest checkpoint of RUN, checked against CASE.
// Only the end time (and the checkpoint schedule) may change between the two.
app::Checkpoint checkpoint_to_continue(const cases::CaseConfig& c, const std::string& run_dir) {
  const std::filesystem::path file = std::filesystem::path(run_dir) / "checkpoint.h5";
  if (!std::filesystem::exists(file))
    throw cases::CaseError("--restart " + run_dir + ": no checkpoint.h5 there (the run stopped before its first checkpoint: run it again)");
  app::Checkpoint ck;
  try {
    ck = app::read_checkpoint(file);
  } catch (const app::CheckpointError& e) {
    throw cases::CaseError(std::string("--restart ") + run_dir + ": " + e.what());
  }
  const auto diff = cases::case_differences(ck.case_toml, c.effective_toml, {"time.t_end", "checkpoint"});
  if (!diff.empty()) {
    std::string keys;
    for (const auto& k : diff) keys += (keys.empty() ? "" : ", ") + k;
    throw cases::CaseError("--restart " + run_dir + ": the case differs from the one the run was started with in " + keys +
                           " (only time.t_end and [checkpoint] may change)");
  }
  return ck;
}

int cmd_run(const std::string& file, std::string out, int threads, bool fixed_threads, const std::vector<std::string>& sets,
            const std::string& restart) {
  cases::CaseConfig c = cases::load_case(file, sets);  // throws before anything is written
  if (!restart.empty()) {
    if (!out.empty() && std::filesystem::absolute(out) != std::filesystem::absolute(restart))
      throw cases::CaseError("--out and --restart name different folders: a continued run writes into its own folder");
    out = restart;
  }
  if (out.empty()) out = (std::filesystem::path("runs") / c.name).string();
  if (threads < 0) throw cases::CaseError("--threads: must be >= 0");
  app::RunOptions opt{.out_dir = out, .threads = threads, .tune_threads = !fixed_threads, .progress = true, .stop = &stop_requested};
  if (const char* f = std::getenv("SURFSPH_FAULT")) opt.fault = f;
  if (!restart.empty()) {
    opt.resume = checkpoint_to_continue(c, restart);
    if (opt.resume->time >= c.t_end - 1e-12) {
      std::fprintf(stderr, "[surfsph] %s is already at t = %.6g s >= t_end = %.6g s: nothing to continue (raise it with --set time.t_end=...)\n",
                   restart.c_str(), opt.resume->time, c.t_end);
      return 0;
    }
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (opt.resume)
    std::fprintf(stderr, "[surfsph] continuing %s in %s from t = %.6g s (step %lld)\n", c.name.c_str(), out.c_str(), opt.resume->time,
                 static_cast<long long>(opt.resume->steps));
  else
    std::fprintf(stderr, "[surfsph] running %s -> %s\n", c.name.c_str(), out.c_str());
  for (const std::string& w : cases::lattice_warnings(c)) std::fprintf(stderr, "[surfsph] warning: %s\n", w.c_str());
  for (const std::string& w : cases::wall_warnings(c)) std::fprintf(stderr, "[surfsph] warning: %s\n", w.c_str());
  app::CaseRun run(std::move(c), opt);
  const app::RunResult r = run.run();
  std::printf("%s: %lld steps in %.2f s (%.3g force evaluations/s, %d threads), mass drift %.2e, energy drift %.3e, %zu particles lost\n",
              r.status.c_str(), static_cast<long long>(r.steps), r.wall_s, r.force_evaluations_per_s(), r.threads, r.mass_drift,
              r.energy_drift, r.lost);
  std::string listing;
  for (const char* f : {"summary.json", "checkpoint.h5", "particles.pvd", "grid.pvd", "gauges.h5", "grid.h5", "diagnostics.csv", "front.csv", "pressure.csv"})
    if (std::filesystem::exists(std::filesystem::path(out) / f)) listing += (listing.empty() ? "" : ", ") + std::string(f);
  std::printf("outputs in %s (%s)\n", std::filesystem::absolute(out).c_str(), listing.c_str());
  std::string again = "surfsph run " + file;
  for (const std::string& o : sets) again += " --set " + o;
  again += " --restart " + out;
  if (r.status == "interrupted") {
    std::fprintf(stderr, "[surfsph] interrupted at t = %.6g s: outputs so far are kept%s\n", run.simulation().time(),
                 r.checkpoint.empty() ? "" : ("; continue with: " + again).c_str());
    return 130;
  }
  if (!r.completed()) {
    std::fprintf(stderr, "error: %s\n", r.status.c_str());
    if (!r.checkpoint.empty())
      std::fprintf(stderr, "[surfsph] the last good state (t = %.6g s) is in %s\n", run.simulation().time(), r.checkpoint.c_str());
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
  run->add_option("--threads,-j", threads, "OpenMP threads, the most it uses (default: all cores)")->check(CLI::NonNegativeNumber);
  bool fixed_threads = false;
  run->add_flag("--fixed-threads", fixed_threads,
                "Use exactly --threads throughout (by default the run times fewer threads now and then and keeps the fastest: "
                "on a busy machine that is fewer; the results are the same)");
  std::vector<std::string> sets;
  std::string restart;
  run->add_option("--restart", restart, "Continue the run in this folder from its newest checkpoint (same case; t_end may grow)")
      ->check(CLI::ExistingDirectory);
  run->add_option("--set", sets, "Override a case key: table.key=value (TOML value; repeatable), e.g. --set time.t_end=1.2");
  CLI::App* check = cli.add_subcommand("check", "Validate a case file and print its size and expected cost");
  check->add_option("case", check_file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", sets, "Override a case key: table.key=value (repeatable)");
  CLI::App* exp = cli.add_subcommand("export", "Export a run's outputs to other formats");
  exp->require_subcommand(1);
  CLI::App* exp_gauges = exp->add_subcommand("gauges", "The gauge series (gauges.h5) as CSV, one file per gauge");
  std::string export_run, export_out;
  bool export_csv = false;
  exp_gauges->add_option("run", export_run, "Run folder (holding gauges.h5)")->required()->check(CLI::ExistingDirectory);
  exp_gauges->add_flag("--csv", export_csv, "Write CSV");
  exp_gauges->add_option("--out,-o", export_out, "Folder for the CSV files (default: RUN/gauges_csv)");
  app::RenderRequest render;
  std::vector<double> range, view;
  std::vector<int> size;
  double t_one = NAN, t_from = NAN, t_to = NAN;
  std::string render_run, render_pvd, render_out;
  CLI::App* rnd = cli.add_subcommand("render", "PNG images of a run's particle or grid snapshots (needs a display: xvfb-run -a)");
  rnd->add_option("run", render_run, "Run folder")->required()->check(CLI::ExistingDirectory);
  rnd->add_option("--what", render.what, "particles or grid")->check(CLI::IsMember({"particles", "grid"}))->capture_default_str();
  rnd->add_option("--field", render.field, "Field to colour by (default: speed for particles, vorticity for the grid)");
  rnd->add_option("--t", t_one, "Snapshot nearest this time, s (default: the latest)");
  rnd->add_option("--from", t_from, "First time of a range, s");
  rnd->add_option("--to", t_to, "Last time of a range, s");
  rnd->add_flag("--all", render.all, "Every snapshot, as numbered PNGs");
  rnd->add_option("--range", range, "Colour range MIN,MAX (default: from the data)")->delimiter(',')->expected(2);
  rnd->add_option("--view", view, "World box x0,x1,z0,z1 in m (default: everything)")->delimiter(',')->expected(4);
  rnd->add_option("--size", size, "Image size W,H in pixels")->delimiter(',')->expected(2)->check(CLI::Range(300, 8000));
  rnd->add_option("--contours", render.contours, "Contour lines on grid fields (0: none)")->check(CLI::Range(0, 100))->capture_default_str();
  rnd->add_option("--pvd", render_pvd, "A .pvd collection to render instead of RUN/<what>.pvd (e.g. phase-averaged fields)");
  rnd->add_option("--out,-o", render_out, "Folder for the PNGs (default: RUN/images)");
  CLI::App* plt = cli.add_subcommand("plot", "PNG line plots of gauge series or CSV tables (needs a display: xvfb-run -a)");
  plt->require_subcommand(1);
  app::GaugePlotRequest gp;
  std::string gp_run, gp_out, tp_csv, tp_out;
  std::vector<int> gp_size, tp_size;
  CLI::App* plt_g = plt->add_subcommand("gauges", "eta(t) or U(t) at the gauges of a run (gauges.h5)");
  plt_g->add_option("run", gp_run, "Run folder")->required()->check(CLI::ExistingDirectory);
  plt_g->add_option("--gauges", gp.gauges, "Gauges to draw (comma-separated; default: all)")->delimiter(',');
  plt_g->add_option("--quantity", gp.quantity, "eta or U")->check(CLI::IsMember({"eta", "U"}))->capture_default_str();
  plt_g->add_option("--out,-o", gp_out, "PNG file (default: RUN/images/gauges_<quantity>.png)");
  plt_g->add_option("--size", gp_size, "W,H in pixels")->delimiter(',')->expected(2)->check(CLI::Range(300, 8000));
  app::TablePlotRequest tp;
  CLI::App* plt_t = plt->add_subcommand("table", "Columns of a CSV table against one of them");
  plt_t->add_option("csv", tp_csv, "CSV file with a header row")->required()->check(CLI::ExistingFile);
  plt_t->add_option("--x", tp.x, "Column for the x axis")->required();
  plt_t->add_option("--y", tp.y, "Columns to draw (comma-separated)")->required()->delimiter(',');
  plt_t->add_flag("--log-x", tp.log_x, "Logarithmic x axis");
  plt_t->add_flag("--log-y", tp.log_y, "Logarithmic y axis");
  plt_t->add_option("--slopes", tp.slopes, "Reference power laws through the first curve, e.g. -1.6667,-3")->delimiter(',');
  plt_t->add_flag("--vertical", tp.swap_axes, "Draw the x column vertically (profiles: u against z)");
  plt_t->add_option("--title", tp.title, "Title (default: the file name)");
  plt_t->add_option("--out,-o", tp_out, "PNG file (default: the CSV's name with .png)");
  plt_t->add_option("--size", tp_size, "W,H in pixels")->delimiter(',')->expected(2)->check(CLI::Range(300, 8000));
  app::WavesRequest wr;
  std::string wr_run, wr_out;
  double wr_period = NAN;
  CLI::App* wav = cli.add_subcommand("waves", "Wave statistics at the gauges (zero up-crossing H, set-up, envelopes, breaking): CSV, JSON, PNG");
  wav->add_option("run", wr_run, "Run folder (gauges.h5, case.toml)")->required()->check(CLI::ExistingDirectory);
  wav->add_option("--warmup", wr.warmup_periods, "Periods left out at the start (plus each gauge's travel time)")->check(CLI::NonNegativeNumber)->capture_default_str();
  wav->add_option("--period", wr_period, "Wave period, s (default: the case's wavemaker)");
  wav->add_option("--out,-o", wr_out, "Folder (default: RUN/waves)");
  app::TurbulenceRequest tr;
  std::string tr_run, tr_out;
  double tr_period = NAN;
  std::vector<double> tr_band;
  CLI::App* tur = cli.add_subcommand("turbulence", "Ensemble statistics at the gauges (u_ens, TKE, Reynolds stresses, profiles, fluxes, spectra): CSV, JSON");
  tur->add_option("run", tr_run, "Run folder (gauges.h5 with u and w, case.toml)")->required()->check(CLI::ExistingDirectory);
  tur->add_option("--warmup", tr.warmup_periods, "Periods left out at the start (plus each gauge's travel time)")->check(CLI::NonNegativeNumber)->capture_default_str();
  tur->add_option("--periods", tr.periods, "Periods averaged (0: all after the warm-up)")->check(CLI::NonNegativeNumber)->capture_default_str();
  tur->add_option("--period", tr_period, "Wave period, s (default: the case's wavemaker)");
  tur->add_option("--gauges", tr.gauges, "Gauges (comma-separated; default: all)")->delimiter(',');
  tur->add_option("--bins", tr.ensemble.blocks_per_period, "Blocks per period")->capture_default_str();
  tur->add_option("--factor", tr.ensemble.transverse_factor, "Transverse factor of the 2-D TKE")->check(CLI::Range(1.0, 2.0))->capture_default_str();
  tur->add_option("--segment", tr.segment, "Welch segment length, blocks")->check(CLI::Range(8, 1 << 20))->capture_default_str();
  tur->add_option("--band", tr_band, "Slope-fit band F_LO,F_HI in Hz (default 1,8)")->delimiter(',')->expected(2);
  tur->add_option("--out,-o", tr_out, "Folder (default: RUN/turbulence)");
  app::ScalesRequest sr;
  std::string sr_case;
  std::vector<double> sr_zones;
  CLI::App* scl = cli.add_subcommand("scales", "Turbulence length scales at the gauges (SPEC §4) and the dx that resolves them, with its cost");
  scl->add_option("case", sr_case, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  scl->add_option("--set", sr.sets, "Override a case key: table.key=value (repeatable)");
  scl->add_option("--zones", sr_zones, "Where the mid and the inner surf zone start, X_MID,X_INNER in m (default SF05's 6.0,6.5)")->delimiter(',')->expected(2);
  scl->add_option("--rate", sr.rate, "Force evaluations per second for the cost")->check(CLI::PositiveNumber)->capture_default_str();
  bench::ReportOptions bo;
  bool bench_no_png = false;
  CLI::App* bch = cli.add_subcommand("bench", "Speed against error: the dam break, the still tank and the flume at three resolutions "
                                              "(results.json, speed_error.png: needs a display, xvfb-run -a)");
  bch->add_flag("--quick", bo.quick, "Coarse and short runs (a smoke run of a minute or two) instead of the full report (about half an hour)");
  bch->add_option("--out,-o", bo.out, "Folder for results.json, speed_error.png and the runs' folders")->capture_default_str();
  bch->add_option("--threads,-j", bo.threads, "OpenMP threads")->check(CLI::PositiveNumber)->capture_default_str();
  bch->add_option("--only", bo.only, "Cases to run (comma-separated: dambreak, still, flume; default: all)")->delimiter(',');
  bch->add_flag("--no-png", bench_no_png, "Do not draw speed_error.png (no display needed)");
  bch->add_flag("--replot", bo.replot, "Run nothing: redraw OUT/speed_error.png from OUT/results.json");
  return app::run_command_line(cli, argc, argv, [&] {
    if (*bch) {
      bo.png = !bench_no_png;
      return bench::report(bo);
    }
    if (*scl) {
      sr.case_file = sr_case;
      if (sr_zones.size() == 2) sr.x_mid = sr_zones[0], sr.x_inner = sr_zones[1];
      std::printf("%s", app::scales_command(sr).summary.c_str());
      return 0;
    }
    if (*tur) {
      tr.run = tr_run;
      tr.out = tr_out;
      if (!std::isnan(tr_period)) tr.period = tr_period;
      if (tr_band.size() == 2) tr.f_lo = tr_band[0], tr.f_hi = tr_band[1];
      const app::TurbulenceReport rep = app::turbulence_command(tr);
      std::printf("%s", rep.summary.c_str());
      for (const auto& n : rep.notes) std::fprintf(stderr, "[surfsph] %s\n", n.c_str());
      for (const auto& f : rep.files) std::printf("%s\n", f.c_str());
      return 0;
    }
    if (*wav) {
      wr.run = wr_run;
      wr.out = wr_out;
      if (!std::isnan(wr_period)) wr.period = wr_period;
      const app::WavesReport rep = app::waves_command(wr);
      std::printf("%s", rep.summary.c_str());
      for (const auto& n : rep.notes) std::fprintf(stderr, "[surfsph] %s\n", n.c_str());
      for (const auto& f : rep.files) std::printf("%s\n", f.c_str());
      return 0;
    }
    if (*plt_g) {
      gp.run = gp_run;
      gp.out = gp_out;
      if (gp_size.size() == 2) gp.size = {gp_size[0], gp_size[1]};
      std::printf("%s\n", app::plot_gauges(gp).c_str());
      return 0;
    }
    if (*plt_t) {
      tp.csv = tp_csv;
      tp.out = tp_out;
      if (tp_size.size() == 2) tp.size = {tp_size[0], tp_size[1]};
      std::printf("%s\n", app::plot_table(tp).c_str());
      return 0;
    }
    if (*rnd) {
      render.run = render_run;
      render.pvd = render_pvd;
      render.out = render_out;
      if (!std::isnan(t_one)) render.t = t_one;
      if (!std::isnan(t_from)) render.from = t_from;
      if (!std::isnan(t_to)) render.to = t_to;
      if (range.size() == 2) render.range = std::array<double, 2>{range[0], range[1]};
      if (view.size() == 4) render.view = std::array<double, 4>{view[0], view[1], view[2], view[3]};
      if (size.size() == 2) render.size = {size[0], size[1]};
      return app::render_run(render).empty() ? 1 : 0;
    }
    if (*check) return cmd_check(check_file, sets);
    if (*exp_gauges) return cmd_export_gauges(export_run, export_csv, export_out);
    return cmd_run(run_file, out, threads, fixed_threads, sets, restart);
  });
}
