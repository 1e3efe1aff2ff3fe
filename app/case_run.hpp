#pragma once
// app/: wires the layers into the `surfsph` program. CaseRun is one run of a case; its
// run() reads top to bottom: set up, step, output, summary.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "analysis/phase_accumulator.hpp"
#include "analysis/series.hpp"
#include "app/checkpoint.hpp"
#include "app/csv_log.hpp"
#include "app/thread_tuner.hpp"
#include "cases/case_config.hpp"
#include "coupling/coupler.hpp"
#include "sph/simulation.hpp"
#include "viz/pvd_collection.hpp"

namespace surfsph::app {

struct RunOptions {
  std::filesystem::path out_dir{};  // empty: no files at all (tests, benchmarks)
  int threads = 0;                // 0: OpenMP's default
  // Let the run choose between `threads` and fewer while it goes (app/thread_tuner.hpp):
  // the results are the same, the time is the best the machine's load allows. Off where a
  // speed is measured at a given thread count (the benchmarks).
  bool tune_threads = true;
  bool progress = true;
  // Polled between steps: when it turns true the run stops cleanly (outputs and summary
  // written, status "interrupted"). The program sets it from SIGINT/SIGTERM.
  const volatile std::sig_atomic_t* stop = nullptr;
  // Continue from this checkpoint of the run in out_dir (`surfsph run --restart`).
  std::optional<Checkpoint> resume{};
  // Fault injection for the tests (SURFSPH_FAULT): "kill-in-checkpoint:K" (SIGKILL in the
  // middle of this process's K-th checkpoint), "kill-in-output:K" (SIGKILL after particle
  // file K is written, before the .pvd lists it), "zero-density:S" (one fluid particle's density
  // set to 0 after step S: a blow-up), "throw-out:S:N" (N fluid particles moved out of the
  // domain after step S).
  std::string fault{};
};

// The output folder cannot be used (not creatable, not writable, full): exit 2, nothing run.
class OutputFolderError : public cases::CaseError {
 public:
  using cases::CaseError::CaseError;
};
// Creates `dir` and proves it writable (a probe file written, synced and removed).
void ensure_writable(const std::filesystem::path& dir);


struct RunResult {
  // "completed", "interrupted", or "failed: <why>" (the run stopped early; its outputs so
  // far are kept)
  std::string status = "completed";
  bool completed() const { return status == "completed"; }
  double wall_s = 0;
  std::int64_t steps = 0, force_evaluations = 0;
  std::int64_t settle_steps = 0;  // steps spent settling before t = 0 (not timed)
  std::size_t particles = 0, fluid = 0, walls = 0, lost = 0, outside_tank_max = 0;
  int threads = 1;                // the most it used
  // with tune_threads: the counts tried and the wall time spent at each
  std::vector<int> thread_counts;
  std::vector<double> thread_wall_s;
  int segments = 1;              // 1 + the restarts this run went through
  std::string checkpoint;        // the newest checkpoint's file ("" when none)
  std::vector<sph::LostParticle> lost_particles;  // this segment's, in order
  double mass_drift = 0, energy_drift = 0;
  sph::Diagnostics start, end;
  analysis::Series front;  // t, max x of the fluid (if the case records it)
  // one per [probes] point, in the case's order: t, p (Pa, coupling/pressure_probes.hpp)
  std::vector<analysis::Series> pressure;
  std::vector<DiagnosticsRow> diagnostics;  // every diagnostics_interval
  double coupling_wall_s = 0;  // projecting onto the grid and gauges
  double accumulate_wall_s = 0;  // adding grid samples to the phase statistics ([turbulence] grid)
  std::int64_t phase_samples = 0;
  double output_wall_s = 0;    // writing files
  std::int64_t grid_samples = 0, gauge_samples = 0;
  // projection time over the solver's own time (wall minus projection and writing)
  double coupling_fraction() const {
    const double solver = wall_s - coupling_wall_s - output_wall_s;
    return solver > 0 ? coupling_wall_s / solver : 0;
  }
  double force_evaluations_per_s() const { return wall_s > 0 ? double(fluid + walls) * force_evaluations / wall_s : 0; }
  double particle_steps_per_s() const { return wall_s > 0 ? double(fluid + walls) * steps / wall_s : 0; }
};

// Particle counts and the expected cost of a case, without running it.
struct CaseEstimate {
  std::size_t fluid = 0, walls = 0;
  double h = 0, c0 = 0, dt = 0;
  double steps = 0, force_evaluations = 0;
  double rate = 0;    // expected force evaluations per second on 2 cores (expected_rate)
  double wall_s = 0;  // force_evaluations / rate
};
// Force evaluations per second to expect on this machine's 2 cores for a scheme, from the
// benchmarks (README, "Speed"): 5.5 M for the plain scheme (dam break, 80 k particles),
// x 0.83 with density diffusion and x 0.85 with XSPH (surfsph-bench terms), x 0.46 with
// the SPS closure and its second neighbour pass (the 10 mm flume: 2.1 M measured).
double expected_rate(const sph::SolverConfig& s);
CaseEstimate estimate(const cases::CaseConfig& c);
double estimate_dt(const cases::CaseConfig& c);  // the time step at rest

class CaseRun {
 public:
  CaseRun(cases::CaseConfig cfg, RunOptions opt);
  RunResult run();
  const sph::Simulation& simulation() const { return *sim_; }
  const coupling::Coupler* coupler() const { return coupler_ ? &*coupler_ : nullptr; }

 private:
  struct Fault {
    int kill_in_checkpoint = 0, kill_in_output = -1;
    std::int64_t zero_density_step = -1, throw_out_step = -1;
    int throw_out_count = 0;
  };
  void set_up();
  void set_up_outputs();
  void resume_outputs(const RunProgress& p);
  void settle();
  void start_standing_wave();
  void write_output();
  void retune(double now);
  void record_front();
  void record_breaking();
  void record_probes();
  void record_diagnostics();
  void update_absorption(bool calibrate);
  void record_lost(const std::vector<sph::LostParticle>& lost);
  void sample_coupling(bool final);
  void flush_series(bool force);
  void report_progress(double wall_s, bool final);
  std::string check_guards(const sph::StepReport& rep);
  void inject_faults();
  void write_checkpoint(double segment_wall_s);
  void write_turbulence_fields();
  void write_summary(const RunResult& r) const;

  cases::CaseConfig cfg_;
  RunOptions opt_;
  Fault fault_;
  std::unique_ptr<sph::Simulation> sim_;
  std::optional<ThreadTuner> tuner_;
  std::optional<viz::PvdCollection> pvd_;
  // counters, logs kept so far, start diagnostics: what a checkpoint saves
  RunProgress progress_;
  double next_output_ = 0, next_front_ = 0, next_probe_ = 0, next_diag_ = 0, next_log_wall_ = 0;
  CsvLog diag_log_, front_log_, probe_log_, lost_log_;
  // [breaking]: the overturn recorder's breaking.csv and when its next sample is due
  CsvLog breaking_log_;
  double next_breaking_ = 0;
  std::size_t lost_total_ = 0;
  std::vector<sph::LostParticle> lost_;
  std::vector<double> vorticity_;
  int checkpoints_written_ = 0;
  double last_checkpoint_wall_ = 0;
  std::int64_t last_checkpoint_step_ = -1;
  double segment_t0_ = 0;
  std::string settle_failure_;  // "interrupted" or "failed: ..." before the clock started
  double settle_wall_ = 0;      // wall s of the settling (counted only where it stopped the run: its steps are then the run's)
  struct SettleStopped {};
  // the Eulerian side (absent when the case has neither grid nor gauges)
  std::optional<coupling::Coupler> coupler_;
  std::optional<coupling::GaugeRecorder> gauge_rec_;
  std::optional<coupling::GridRecorder> grid_rec_;
  std::optional<viz::PvdCollection> grid_pvd_;
  double next_gauge_ = 0, next_grid_ = 0, next_vti_ = 0, last_flush_wall_ = 0, output_wall_ = 0;
  double flush_gap_s_ = 1.0;  // wall time from one series flush to the next: doubles up to 300 s
  // [wavemaker] absorption: the surface finder of its gauge, the target wave, the log and schedule
  std::optional<coupling::Projector> absorption_projector_;
  sph::TargetWave absorption_target_;
  CsvLog absorption_log_;
  double next_absorption_ = 0, absorption_wall_ = 0;
  // [turbulence] grid: the online phase statistics and when the next grid sample is due
  std::optional<analysis::PhaseAccumulator> phase_;
  double next_phase_ = 0, accumulate_wall_ = 0;
};

}  // namespace surfsph::app
