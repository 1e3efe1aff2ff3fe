#pragma once
// bench/: the `surfsph-bench` subcommands and what they share. Every subcommand prints a
// report to stdout and writes no files (fuzz and progressive: scratch files in the temporary
// folder only, removed).
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "analysis/series.hpp"
#include "app/case_run.hpp"
#include "cases/case_config.hpp"
#include "cases/standing_wave.hpp"

namespace surfsph::bench {

// --- common.cpp -------------------------------------------------------------------------

// The header line of every report: what runs, the machine's thread count, the date/time,
// and the caveat that the figures come from one run on a possibly shared machine.
void print_header(const char* what);

// `file` as given if it exists (relative to the current directory), else relative to the
// source tree. Throws cases::CaseError naming both places when neither holds it.
std::filesystem::path find_file(const std::filesystem::path& file);

// Loads a case for benchmarking, with `sets` (table.key=value, as `surfsph run --set`) applied:
// no particle output; dx (and with it h) and t_end replaced where the argument is > 0.
cases::CaseConfig load_bench_case(const std::filesystem::path& file, double dx, double t_end,
                                  const std::vector<std::string>& sets = {});
// A variant of `dissipation` or `progressive`: the case with the variant's and the user's --set
// keys at dx, or, where the reader refuses that combination (mDBC walls without density
// diffusion, say), nothing, after a row "VARIANT DX  refused: REASON": the table goes on.
std::optional<cases::CaseConfig> load_variant_case(const std::filesystem::path& file, const char* variant, double dx,
                                                   const std::vector<std::string>& variant_sets,
                                                   const std::vector<std::string>& user_sets);

// One run with no files and no progress line, on `threads` threads (0: OpenMP's default),
// with the solver's own description of the scheme it assembled (to confirm the set-up).
struct Run {
  app::RunResult result;
  std::string scheme;
};
Run run_case(const cases::CaseConfig& c, int threads);

// The height and length of the case's first fluid block: the column's H and L (dam break),
// the still water depth d (still tank).
struct Column {
  double height = 0, length = 0;
};
Column first_column(const cases::CaseConfig& c);

// Mean number of other particles (fluid or wall, not lost) within `radius` of each one:
// neighbour pairs per particle and force evaluation.
double mean_neighbours(const sph::Particles& P, double radius);

// What the still tank must show (still_tank.cpp): over the diagnostics rows.
struct StillStats {
  double p_bed_err = 0;  // max over rows of |p_bed / (rho0 g d) - 1|
  double p_bed_start = 0, p_bed_end = 0;  // p_bed / (rho0 g d): an error already at t = 0 is the set-up's
  double speed = 0;      // max over rows of u_max / sqrt(g d)
  double ke_start = 0, ke_max = 0, ke_first = 0, ke_second = 0;  // J/m; means over each half of the run
  std::size_t outside = 0, lost = 0;
};
StillStats still_stats(const app::RunResult& r, double rho0, double g, double d);

// --- subcommands ------------------------------------------------------------------------

struct DambreakOptions {
  std::string case_file = "cases/dambreak_lobovsky.toml";
  std::string reference = "../shared/data/lobovsky2014_front_ETSIN_H0.300.csv";
  // about 5.5k, 20k and 78k particles in all (fluid and walls), each spacing half the last
  std::vector<double> dx{0.0062, 0.0031, 0.00155};
  std::vector<int> threads{1, 2};
  double t_end = 0;        // <= 0: the case's t_end
  double max_evals = 1e9;  // per run: shorter simulated time where the estimate exceeds it (0: no cap)
  bool quick = false;      // t_end = 0.02 s
  std::vector<std::string> sets;  // case keys overridden (--set)
};
int dambreak(const DambreakOptions& o);

// busy.cpp: wall time alone and beside a busy loop, per fixed thread count and tuned.
struct BusyOptions {
  std::string case_file = "cases/dambreak_lobovsky.toml";
  double dx = 0.02, t_end = 0.2;  // the case: 2 378 particles, the first 0.2 s
  int threads = 0;                // the most: 0, every hardware thread
  int rounds = 3;
  std::vector<std::string> sets;
};
int busy(const BusyOptions& o);

struct TermsOptions {
  std::string case_file = "cases/dambreak_lobovsky.toml";
  double dx = 0.005, t_end = 0.05;
  int threads = 2;
};
int terms(const TermsOptions& o);

struct StillTankOptions {
  std::string case_file = "cases/still_tank.toml";
  double dx = 0, t_end = 0;  // <= 0: the case's
  int threads = 0;
  std::vector<std::string> sets;  // case keys overridden (--set)
};
int still_tank(const StillTankOptions& o);

struct CouplingOptions {
  std::string case_file = "cases/dambreak_lobovsky.toml";
  double dx = 0.01, t_end = 0.3;
  double interval = 0.01;  // 100 Hz
  std::vector<std::string> fields{"u", "w", "p", "vorticity"};
  int threads = 2;
};
int coupling(const CouplingOptions& o);

struct FuzzOptions {
  long count = 10000;              // in-process mutations
  unsigned long long seed = 1;
  std::vector<std::string> cases;  // empty: every cases/*.toml
  int cli = 50;                    // mutations run through the surfsph program
  double cli_t_end = 0.001;        // simulated time of those runs, s
  long show = -1, show_cli = -1;   // >= 0: print that one input and its verdict only
};
int fuzz(const FuzzOptions& o);

// dissipation.cpp: a standing wave's loss per period against the analytic viscous rate,
// per boundary treatment and term, at several resolutions (cases/standing_wave.toml).
struct DissipationOptions {
  std::string case_file = "cases/standing_wave.toml";
  std::vector<double> dx{0.02, 0.01, 0.005};  // d/dx = 17, 34, 68
  double periods = 10;
  std::vector<std::string> variants;  // empty: all
  int threads = 1;
  std::vector<std::string> sets;      // applied over every variant
};
int dissipation(const DissipationOptions& o);
// What one standing-wave run shows (NaN where not measurable).
struct StandingWaveDecay {
  double gamma = std::numeric_limits<double>::quiet_NaN();            // amplitude decay rate, 1/s
  double loss_per_period = std::numeric_limits<double>::quiet_NaN();  // 1 - exp(-gamma T_linear)
  double period = std::numeric_limits<double>::quiet_NaN();           // from the kinetic energy's maxima, s
  double period_linear = 0;                                           // linear theory's, s
  double energy_start = 0, energy_end = 0, energy_linear = 0;         // wave energy, J/m (linear: rho g a^2 L / 4)
  double total_drift = std::numeric_limits<double>::quiet_NaN();      // (E_total(end) - E_total(0)) / energy_start
  double noise = std::numeric_limits<double>::quiet_NaN();            // rms velocity off the mode's shape / (a omega), at the end
};
StandingWaveDecay standing_wave_decay(const app::RunResult& r, const sph::Particles& P, const cases::StandingWave& w, double rho0,
                                      double g, double length);

// The variants of `dissipation` and `progressive`: the case file's scheme (the flume's)
// first, then one change at a time (--set keys).
struct DissipationVariant {
  const char* name;
  const char* what;
  std::vector<std::string> sets;
};
const std::vector<DissipationVariant>& dissipation_variants();
// The named variants in the table's order (all for an empty list); throws cases::CaseError
// naming an unknown one and the known ones.
std::vector<const DissipationVariant*> choose_variants(const std::vector<std::string>& names);

// progressive.cpp: a small progressive wave's height decay per wavelength along a long flat
// flume, against the analytic viscous rate (cases/progressive_flume.toml).
struct ProgressiveOptions {
  std::string case_file = "cases/progressive_flume.toml";
  std::vector<double> dx{0.02, 0.01};  // d/dx = 17, 34
  std::vector<std::string> variants{"flume"};
  int threads = 1;
  std::vector<std::string> sets;  // applied over every variant
  bool verbose = false;           // each gauge's H
};
int progressive(const ProgressiveOptions& o);
// What one progressive-wave run shows (NaN where not measurable).
struct ProgressiveDecay {
  struct Gauge {
    std::string name;
    double x = 0, H = std::numeric_limits<double>::quiet_NaN();  // mean zero up-crossing H in the gauge's window
    int waves = 0;
  };
  std::vector<Gauge> gauges;  // by x
  double wavelength = 0, c_g = 0;  // linear theory's at the case's period and depth
  double kappa = std::numeric_limits<double>::quiet_NaN();                // spatial decay rate of H, 1/m
  double H0 = std::numeric_limits<double>::quiet_NaN();                   // the fit's H at x = 0
  double loss_per_wavelength = std::numeric_limits<double>::quiet_NaN();  // 1 - exp(-kappa lambda)
  double fit_rms = std::numeric_limits<double>::quiet_NaN();              // rms of ln H about the fit
  int gauges_used = 0;
  double loss_viscous = 0, loss_bed = 0;  // the analytic losses per wavelength (interior; a no-slip bed's Stokes layer)
};
// From a run's gauges.h5 and its case (window and fit: progressive.cpp).
ProgressiveDecay progressive_decay(const std::filesystem::path& gauges_h5, const cases::CaseConfig& c);

// `surfsph bench` (report.cpp): the dam break, the still tank and the flume at three
// resolutions each, speed against error; OUT/results.json, OUT/speed_error.png, and each
// run's files in OUT/runs/.
struct ReportOptions {
  bool quick = false;  // coarse and short: a smoke run of a minute or two
  std::filesystem::path out = "bench";
  int threads = 2;
  std::vector<std::string> only;  // dambreak, still, flume (empty: all)
  bool png = true;                // needs a display (xvfb-run -a)
  bool replot = false;            // only redraw OUT/speed_error.png from OUT/results.json
};
int report(const ReportOptions& o);

}  // namespace surfsph::bench
