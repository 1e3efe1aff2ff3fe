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

#include "analysis/series.hpp"
#include "app/csv_log.hpp"
#include "cases/case_config.hpp"
#include "coupling/coupler.hpp"
#include "sph/simulation.hpp"
#include "viz/pvd_collection.hpp"

namespace surfsph::app {

struct RunOptions {
  std::filesystem::path out_dir;  // empty: no files at all (tests, benchmarks)
  int threads = 0;                // 0: OpenMP's default
  bool progress = true;
  // Polled between steps: when it turns true the run stops cleanly (outputs and summary
  // written, status "interrupted"). The program sets it from SIGINT/SIGTERM.
  const volatile std::sig_atomic_t* stop = nullptr;
};

// One row of diagnostics.csv.
struct DiagnosticsRow {
  double t, dt;
  std::int64_t steps;
  sph::Diagnostics d;
  double p_bed;  // mean over fluid particles within 1.5 dx of the bed of P + rho0 g (z - z_bed)
  std::size_t outside_tank;
};

struct RunResult {
  // "completed", "interrupted", or "failed: <why>" (the run stopped early; its outputs so
  // far are kept)
  std::string status = "completed";
  bool completed() const { return status == "completed"; }
  double wall_s = 0;
  std::int64_t steps = 0, force_evaluations = 0;
  std::int64_t settle_steps = 0;  // steps spent settling before t = 0 (not timed)
  std::size_t particles = 0, fluid = 0, walls = 0, lost = 0, outside_tank_max = 0;
  int threads = 1;
  double mass_drift = 0, energy_drift = 0;
  sph::Diagnostics start, end;
  analysis::Series front;  // t, max x of the fluid (if the case records it)
  std::vector<DiagnosticsRow> diagnostics;  // every diagnostics_interval
  double coupling_wall_s = 0;  // projecting onto the grid and gauges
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
};
CaseEstimate estimate(const cases::CaseConfig& c);
double estimate_dt(const cases::CaseConfig& c);  // the time step at rest

class CaseRun {
 public:
  CaseRun(cases::CaseConfig cfg, RunOptions opt);
  RunResult run();
  const sph::Simulation& simulation() const { return *sim_; }
  const coupling::Coupler* coupler() const { return coupler_ ? &*coupler_ : nullptr; }

 private:
  void set_up();
  void write_output();
  void record_front();
  void record_diagnostics();
  void sample_coupling(bool final);
  void flush_series(bool force);
  void report_progress(double wall_s, bool final);
  void write_summary(const RunResult& r) const;

  cases::CaseConfig cfg_;
  RunOptions opt_;
  std::unique_ptr<sph::Simulation> sim_;
  std::optional<viz::PvdCollection> pvd_;
  int output_index_ = 0;
  double next_output_ = 0, next_front_ = 0, next_diag_ = 0, next_log_wall_ = 0;
  CsvLog diag_log_, front_log_;
  std::vector<DiagnosticsRow> diag_;
  std::size_t outside_max_ = 0;
  std::int64_t settle_steps_ = 0;
  analysis::Series front_;
  std::vector<double> vorticity_;
  // the Eulerian side (absent when the case has neither grid nor gauges)
  std::optional<coupling::Coupler> coupler_;
  std::optional<coupling::GaugeRecorder> gauge_rec_;
  std::optional<coupling::GridRecorder> grid_rec_;
  std::optional<viz::PvdCollection> grid_pvd_;
  double next_gauge_ = 0, next_grid_ = 0, next_vti_ = 0, last_flush_wall_ = 0, output_wall_ = 0;
  std::int64_t grid_samples_ = 0, gauge_samples_ = 0;
  int vti_index_ = 0;
};

}  // namespace surfsph::app
