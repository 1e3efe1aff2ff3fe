#include "app/case_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cases/geometry.hpp"
#include "cases/standing_wave.hpp"
#include "grid/wall_clock.hpp"

namespace surfsph::app {

double estimate_dt(const cases::CaseConfig& c) {
  // at rest: the acoustic limit h/c0 or the gravity limit sqrt(h/g)
  const double dt_f = c.solver.g > 0 ? std::sqrt(c.solver.h / c.solver.g) : 1e30;
  return c.solver.fixed_dt > 0 ? c.solver.fixed_dt : c.solver.cfl * std::min(dt_f, c.solver.h / c.solver.c0);
}

CaseEstimate estimate(const cases::CaseConfig& c) {
  const cases::Scene scene = cases::build_scene(c);
  CaseEstimate e;
  e.fluid = scene.fluid;
  e.walls = scene.walls;
  e.h = c.solver.h;
  e.c0 = c.solver.c0;
  e.dt = estimate_dt(c);
  e.steps = std::ceil((c.settle + c.t_end) / e.dt);
  e.force_evaluations = double(sph::evaluations_per_step(c.solver.integrator)) * e.steps * double(e.fluid + e.walls);
  e.rate = expected_rate(c.solver);
  e.wall_s = e.force_evaluations / e.rate;
  return e;
}

EstimateComparison compare_with_estimate(const cases::CaseConfig& c, const RunResult& r, double simulated_s) {
  EstimateComparison e;
  const double dt = estimate_dt(c);
  e.rate = expected_rate(c.solver);
  if (!(dt > 0) || !(e.rate > 0)) return e;
  e.steps = simulated_s / dt;
  e.wall_s = e.steps * sph::evaluations_per_step(c.solver.integrator) * double(r.particles) / e.rate;
  if (e.steps > 0) e.steps_ratio = double(r.steps) / e.steps;
  if (e.wall_s > 0) e.wall_ratio = r.wall_s / e.wall_s;
  e.rate_ratio = r.force_evaluations_per_s() / e.rate;
  return e;
}

// Calibrated on this machine's 2 cores: the dam break for the plain scheme, `surfsph-bench
// terms` for diffusion and XSPH, the 10 mm flume for SPS, which costs more there than in the
// dam break.
double expected_rate(const sph::SolverConfig& s) {
  double rate = 8.5e6;
  if (s.density == sph::DensityTreatment::antuono2010 || s.renormalise_where_cut) rate *= 0.96 / 1.10;  // + the gradient's sums in the pair loop (20 mm flume)
  else if (s.density == sph::DensityTreatment::molteni2009 || s.density == sph::DensityTreatment::fourtakas2019) rate *= 0.96;
  if (s.xsph_eps > 0) rate *= 0.89;
  if (s.viscosity == sph::ViscosityType::laminar_sps) rate *= 0.72;
  return rate;
}

CaseRun::CaseRun(cases::CaseConfig cfg, RunOptions opt)
    : cfg_(std::move(cfg)), opt_(std::move(opt)), faults_(opt_.fault), guards_(cfg_), checkpoints_(cfg_.checkpoint, opt_.out_dir, faults_) {}

// One run, or one more segment of a run continued from its checkpoint.
RunResult CaseRun::run() {
  set_up();
  RunResult r;
  const bool fresh = progress_.segments == 1;
  if (fresh) progress_.start = sim_->diagnostics(cfg_.geometry.bed_min());
  r.start = progress_.start;
  r.particles = sim_->particles().size();
  r.walls = sim_->particles().count(sph::Kind::wall);
  r.fluid = r.particles - r.walls;

  const double t0 = now_s();
  checkpoints_.start(t0);
  segment_t0_ = sim_->time();
  double last_progress = 0;
  if (!settle_failure_.empty()) {
    r.status = settle_failure_;
    checkpoints_.keep_out(sim_->steps());  // keep the (unsettled) state out of any checkpoint
  }
  try {
    if (!settle_failure_.empty()) throw SettleStopped{};
    if (fresh) {  // the t = 0 outputs (a continued run has them already)
      outputs_->write_particles();
      probes_->record_all();
      outputs_->sample_grid_and_gauges(false);
      if (absorption_) absorption_->calibrate();
    }
    while (sim_->time() < cfg_.t_end - 1e-12) {
      if (opt_.stop && *opt_.stop) { r.status = "interrupted"; break; }
      faults_.before_step(*sim_);
      const sph::StepReport& rep = sim_->step();
      probes_->record_lost(rep.lost);
      if (const std::string why = guards_.check(rep, *sim_, probes_->lost_total()); !why.empty()) {
        if (rep.nonfinite > 0) sim_->rollback();  // keep the last good state for the checkpoint
        r.status = "failed: " + why;
        break;
      }
      if (absorption_ && absorption_->due()) absorption_->update();
      probes_->record_due();
      if (outputs_->particles_due()) outputs_->write_particles();
      outputs_->sample_grid_and_gauges(false);
      const double now = now_s(), wall = now - t0;
      retune(now);
      if (checkpoints_.due(sim_->steps(), now)) write_checkpoint(wall);
      if (wall - last_progress > 0.5) { report_progress(wall, false); last_progress = wall; }
    }
  } catch (const SettleStopped&) {
  } catch (const std::exception& e) {  // an output failed (full disk, folder gone): stop, keep what can be kept
    r.status = std::string("failed: ") + e.what();
  }
  end_segment(r, t0);
  return r;
}

void CaseRun::set_up() {
#ifdef _OPENMP
  if (opt_.threads > 0) omp_set_num_threads(opt_.threads);
  if (opt_.tune_threads && omp_get_max_threads() > 1) tuner_.emplace(omp_get_max_threads());
#endif
  if (!opt_.out_dir.empty()) ensure_writable(opt_.out_dir);  // before any work
  cases::Scene scene = cases::build_scene(cfg_);
  sim_ = std::make_unique<sph::Simulation>(cfg_.solver, std::move(scene.particles), scene.box);
  const coupling::CouplingConfig& cc = cfg_.coupling;
  if (cc.grid.enabled || !cc.gauges.gauges.empty()) {
    const cases::Geometry geo = cfg_.geometry;
    coupler_.emplace(cc, cfg_.solver, [geo](double x) { return geo.bed_z(x); }, geo.tank_length);
  }
  std::vector<double> paddle_state;
  const bool continued = opt_.resume.has_value();
  if (continued) {
    Checkpoint& c = *opt_.resume;
    paddle_state = std::move(c.paddle_state);
    sim_->restore(std::move(c.particles), c.time, c.steps, c.last_dt);
    progress_ = c.progress;
    ++progress_.segments;
    opt_.resume.reset();
  }
  outputs_.emplace(cfg_, progress_, *sim_, coupler_ ? &*coupler_ : nullptr, opt_.out_dir, faults_);
  probes_.emplace(cfg_, progress_, *sim_, opt_.progress);
  if (!opt_.out_dir.empty()) open_outputs(continued);
  if (!continued) {
    settle();
    if (cfg_.initial.standing_wave && settle_failure_.empty()) start_standing_wave();
  }
  if (cfg_.wavemaker.enabled && !cfg_.wavemaker.absorption) sim_->set_paddle(cases::paddle_motion(cfg_.wavemaker, cfg_.solver.g));
  if (cfg_.wavemaker.enabled && cfg_.wavemaker.absorption) {
    absorption_.emplace(cfg_, *sim_, paddle_state);
    if (!opt_.out_dir.empty() && !continued) absorption_->open_log(opt_.out_dir);
    if (!opt_.out_dir.empty() && !paddle_state.empty()) absorption_->resume_log(opt_.out_dir);
  }
}

// The run's files: new, or continued from the checkpoint's counts (the same files, in the
// same order).
void CaseRun::open_outputs(bool continued) {
  if (continued) {
    outputs_->resume_particle_files();
    probes_->resume_logs(opt_.out_dir);
    outputs_->resume_series();
  } else {
    outputs_->open_particle_files();
    probes_->open_logs(opt_.out_dir);
    outputs_->open_series();
  }
}

// Relaxes the lattice start with damped velocities, u <- u exp(-dt/tau), then starts the clock.
void CaseRun::settle() {
  if (cfg_.settle <= 0) return;
  if (opt_.progress) std::fprintf(stderr, "[surfsph] settling for %.3g s (damping time %.3g s)\n", cfg_.settle, cfg_.settle_damping_time);
  const double t0 = now_s();
  struct Clock {  // every way out of the loop records the wall time
    double& wall; double t0;
    ~Clock() { wall = now_s() - t0; }
  } clock{settle_wall_, t0};
  double next_settle_log = 10.0;
  while (sim_->time() < cfg_.settle) {
    // a stop or a blow-up before the clock starts leaves nothing to continue: no checkpoint
    if (opt_.stop && *opt_.stop) { settle_failure_ = "interrupted"; return; }
    const sph::StepReport& rep = sim_->step();
    if (rep.nonfinite > 0) {
      settle_failure_ = "failed: while settling: " + guards_.check(rep, *sim_, probes_->lost_total());
      return;
    }
    sim_->damp_velocities(std::exp(-sim_->last_dt() / cfg_.settle_damping_time));
    retune(now_s());
    if (opt_.progress && now_s() - t0 >= next_settle_log) {  // a fine settle can take minutes: say so
      next_settle_log += 10.0;
      std::fprintf(stderr, "[surfsph] settling: t=%.4f/%.4g s step=%lld wall=%.1f s\n", sim_->time(), cfg_.settle,
                   static_cast<long long>(sim_->steps()), now_s() - t0);
    }
  }
  progress_.settle_steps = sim_->steps();
  sim_->damp_velocities(0.0);
  sim_->reset_clock();
}

// [initial] standing_wave: the fluid takes the linear wave's velocities (flat surface, t = 0).
void CaseRun::start_standing_wave() {
  const cases::StandingWave wave = cases::standing_wave(cfg_);
  sph::Particles& P = sim_->particles();
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) wave.velocity(P.x[a], P.z[a], 0.0, P.u[a], P.w[a]);
}

// After a step ending at wall time `now`: the thread count the tuner picks for the next ones.
void CaseRun::retune(double now) {
#ifdef _OPENMP
  if (!tuner_) return;
  const int before = tuner_->threads(), next = tuner_->after_step(now);
  if (next != before) omp_set_num_threads(next);
#else
  (void)now;
#endif
}

void CaseRun::report_progress(double wall_s, bool final) {
  if (!opt_.progress) return;
  // the fraction done in this segment (a continued run started at segment_t0_)
  const double t = sim_->time(), frac = std::min(1.0, (t - segment_t0_) / std::max(1e-300, cfg_.t_end - segment_t0_));
  const double eta = frac > 0 ? wall_s * (1 - frac) / frac : 0;
  if (isatty(fileno(stderr))) {
    std::fprintf(stderr, "\r  t = %8.4f / %.4f s  step %9lld  dt = %.2e s  wall %7.1f s  ETA %7.1f s ", t, cfg_.t_end,
                 static_cast<long long>(sim_->steps()), sim_->last_dt(), wall_s, eta);
    if (final) std::fprintf(stderr, "\n");
  } else if (final || wall_s >= next_log_wall_) {
    std::fprintf(stderr, "[surfsph] t=%.4f/%.4f s step=%lld dt=%.3e s wall=%.1f s eta=%.1f s\n", t, cfg_.t_end,
                 static_cast<long long>(sim_->steps()), sim_->last_dt(), wall_s, eta);
    next_log_wall_ = wall_s + 10.0;
  }
  std::fflush(stderr);
}

// Everything the run needs to continue from here: the particles, the clock, and the
// progress of every part (with this segment's wall times added).
void CaseRun::write_checkpoint(double segment_wall_s) {
  if (!checkpoints_.enabled()) return;
  outputs_->flush_series(true);  // the series files hold at least the rows the checkpoint counts
  Checkpoint c;
  c.case_toml = cfg_.effective_toml;
  c.time = sim_->time();
  c.last_dt = sim_->last_dt();
  c.steps = sim_->steps();
  c.particles = sim_->particles();
  if (absorption_) c.paddle_state = sim_->paddle()->state_values();
  c.progress = progress_;
  c.progress.wall_s += segment_wall_s;
  c.progress.output_wall_s += outputs_->wall_s();
  if (outputs_->phase()) c.progress.phase_sums = outputs_->phase()->sums();
  if (coupler_) c.progress.coupling_wall_s += coupler_->wall_s();
  checkpoints_.write(c);
}

// The end of a segment, however it stopped: the series flushed, a last checkpoint, the
// result, the files closed and the summary written.
void CaseRun::end_segment(RunResult& r, double t0) {
  try {
    outputs_->flush_series(true);
  } catch (const std::exception& e) {
    if (r.completed()) r.status = std::string("failed: ") + e.what();
  }
  const double segment_wall = now_s() - t0;
  r.checkpoint = "";
  if (checkpoints_.enabled() && !checkpoints_.at(sim_->steps())) {
    try {
      write_checkpoint(segment_wall);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[surfsph] %s\n", e.what());
      if (r.completed()) r.status = std::string("failed: ") + e.what();
    }
  }
  if (checkpoints_.any() && settle_failure_.empty()) r.checkpoint = (opt_.out_dir / "checkpoint.h5").string();
  fill_result(r, segment_wall);
  if (r.completed() && r.end.fluid == 0) r.status = "failed: every fluid particle left the domain";
  close_outputs(r);
}

void CaseRun::fill_result(RunResult& r, double segment_wall) {
  r.wall_s = progress_.wall_s + segment_wall + (settle_failure_.empty() ? 0.0 : settle_wall_);
  r.output_wall_s = progress_.output_wall_s + outputs_->wall_s();
  r.coupling_wall_s = progress_.coupling_wall_s + (coupler_ ? coupler_->wall_s() : 0.0);
  r.grid_samples = progress_.grid_samples;
  r.gauge_samples = progress_.gauge_samples;
  r.segments = progress_.segments;
  r.lost_particles = probes_->lost();
  report_progress(segment_wall, true);

  r.end = sim_->diagnostics(cfg_.geometry.bed_min());
  r.steps = sim_->steps();
  r.settle_steps = progress_.settle_steps;
  r.force_evaluations = sim_->force_evaluations();
  r.lost = r.end.lost;
  r.outside_tank_max = std::max(progress_.outside_max, cases::count_outside_tank(sim_->particles(), cfg_.geometry));
#ifdef _OPENMP
  r.threads = omp_get_max_threads();
  if (tuner_) {
    r.threads = tuner_->candidates().front();
    r.thread_counts = tuner_->candidates();
    r.thread_wall_s = tuner_->wall_at();
    omp_set_num_threads(r.threads);
  }
#endif
  r.mass_drift = (r.end.mass - r.start.mass) / r.start.mass;
  r.energy_drift = (r.end.total() - r.start.total()) / std::max(1e-300, std::abs(r.start.total()));
  r.front = progress_.front;
  if (const std::size_t n = cfg_.probes.probes.size(); n > 0) {
    r.pressure.assign(n, {});
    const std::vector<double>& rows = progress_.probe_rows;
    for (std::size_t i = 0; i + n < rows.size(); i += n + 1)
      for (std::size_t k = 0; k < n; ++k) {
        r.pressure[k].t.push_back(rows[i]);
        r.pressure[k].y.push_back(rows[i + 1 + k]);
      }
  }
  r.diagnostics = progress_.diagnostics;
  r.accumulate_wall_s = outputs_->accumulate_wall_s();
  r.phase_samples = progress_.phase_samples;
}

void CaseRun::close_outputs(RunResult& r) {
  try {
    if (outputs_->phase() && !opt_.out_dir.empty()) outputs_->write_turbulence_fields();
    probes_->close();
    if (absorption_) absorption_->close();
    outputs_->close();
    if (!opt_.out_dir.empty()) outputs_->write_summary(r, absorption_ ? &*absorption_ : nullptr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[surfsph] %s\n", e.what());
    if (r.completed()) r.status = std::string("failed: ") + e.what();
  }
}

}  // namespace surfsph::app
