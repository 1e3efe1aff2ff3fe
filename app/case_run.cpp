#include "app/case_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cases/geometry.hpp"
#include "viz/grid_vti.hpp"
#include "viz/particle_vtu.hpp"

namespace surfsph::app {

namespace {
double now_s() {
  using clk = std::chrono::steady_clock;
  return std::chrono::duration<double>(clk::now().time_since_epoch()).count();
}
}  // namespace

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
  e.force_evaluations = 2.0 * e.steps * double(e.fluid + e.walls);
  return e;
}

CaseRun::CaseRun(cases::CaseConfig cfg, RunOptions opt) : cfg_(std::move(cfg)), opt_(std::move(opt)) {}

void CaseRun::set_up() {
#ifdef _OPENMP
  if (opt_.threads > 0) omp_set_num_threads(opt_.threads);
#endif
  cases::Scene scene = cases::build_scene(cfg_);
  sim_ = std::make_unique<sph::Simulation>(cfg_.solver, std::move(scene.particles), scene.box);
  if (!opt_.out_dir.empty()) {
    std::filesystem::create_directories(opt_.out_dir);
    // the case as run (the file with any --set overrides), beside its outputs
    if (!cfg_.effective_toml.empty()) {
      std::string head = "# " + cfg_.file.string() + " as run by surfsph";
      for (const std::string& o : cfg_.overrides) head += ", --set " + o;
      viz::write_atomically(opt_.out_dir / "case.toml", head + "\n" + cfg_.effective_toml);
    }
    if (cfg_.output.particles) pvd_.emplace(opt_.out_dir / "particles.pvd");
    diag_log_ = CsvLog(opt_.out_dir / "diagnostics.csv",
                       "t_s,step,dt_s,kinetic_J_per_m,potential_J_per_m,internal_J_per_m,total_J_per_m,"
                       "u_max_m_per_s,lost,outside_tank,p_bed_Pa");
    if (cfg_.output.front_interval > 0) front_log_ = CsvLog(opt_.out_dir / "front.csv", "t_s,x_front_m");
  }
  const coupling::CouplingConfig& cc = cfg_.coupling;
  if (cc.grid.enabled || !cc.gauges.gauges.empty()) {
    const cases::Geometry geo = cfg_.geometry;
    coupler_.emplace(cc, cfg_.solver, [geo](double x) { return geo.bed_z(x); }, geo.tank_length);
    if (!opt_.out_dir.empty()) {
      if (coupler_->has_gauges()) gauge_rec_.emplace(opt_.out_dir / "gauges.h5", *coupler_, cfg_.name);
      if (cc.grid.enabled && cc.grid.interval > 0) grid_rec_.emplace(opt_.out_dir / "grid.h5", *coupler_, cfg_.name);
      if (cc.grid.enabled && cc.grid.vti_interval > 0) {
        std::filesystem::create_directories(opt_.out_dir / "grid");
        grid_pvd_.emplace(opt_.out_dir / "grid.pvd");
      }
    }
  }
  if (cfg_.settle > 0) {
    // relax the lattice start with damped velocities, u <- u exp(-dt/tau), then start the clock
    if (opt_.progress) std::fprintf(stderr, "[surfsph] settling for %.3g s (damping time %.3g s)\n", cfg_.settle, cfg_.settle_damping_time);
    while (sim_->time() < cfg_.settle && !(opt_.stop && *opt_.stop)) {
      sim_->step();
      sim_->damp_velocities(std::exp(-sim_->last_dt() / cfg_.settle_damping_time));
    }
    settle_steps_ = sim_->steps();
    sim_->damp_velocities(0.0);
    sim_->reset_clock();
  }
  if (cfg_.wavemaker.enabled) {
    const cases::WavemakerConfig& w = cfg_.wavemaker;
    sim_->set_paddle(sph::PistonMotion::make(w.period, w.height, w.depth, cfg_.solver.g, w.second_order, w.ramp_periods));
  }
}

void CaseRun::write_output() {
  const double t0 = now_s();
  if (pvd_) {
    const bool vort = std::find(cfg_.output.particle_fields.begin(), cfg_.output.particle_fields.end(), "vorticity") !=
                      cfg_.output.particle_fields.end();
    if (vort) sim_->vorticity(vorticity_);
    char name[64];
    std::snprintf(name, sizeof name, "particles_%05d.vtu", output_index_);
    std::filesystem::create_directories(opt_.out_dir / "particles");
    viz::write_particles_vtu(opt_.out_dir / "particles" / name, sim_->particles(), sim_->eos(), sim_->time(),
                             {cfg_.output.particle_fields, vort ? &vorticity_ : nullptr, cfg_.solver.dx});
    pvd_->add(sim_->time(), std::string("particles/") + name);
  }
  ++output_index_;
  next_output_ = output_index_ * cfg_.output_interval;
  output_wall_ += now_s() - t0;
}

void CaseRun::sample_coupling(bool final) {
  if (!coupler_) return;
  const double t = sim_->time(), eps = 1e-12;
  const coupling::CouplingConfig& cc = coupler_->config();
  if (coupler_->has_gauges() && t >= next_gauge_ - eps) {
    const auto& samples = coupler_->sample_gauges(*sim_);
    const double t0 = now_s();
    if (gauge_rec_) gauge_rec_->record(t, samples);
    output_wall_ += now_s() - t0;
    ++gauge_samples_;
    next_gauge_ = gauge_samples_ * cc.gauges.interval;
  }
  const bool h5 = cc.grid.enabled && cc.grid.interval > 0 && t >= next_grid_ - eps;
  const bool vti = cc.grid.enabled && cc.grid.vti_interval > 0 && t >= next_vti_ - eps;
  if (h5 || vti) {
    const grid::NodeFields& f = coupler_->sample_grid(*sim_);
    const double t0 = now_s();
    if (h5) {
      if (grid_rec_) grid_rec_->record(t, f);
      ++grid_samples_;
      next_grid_ = grid_samples_ * cc.grid.interval;
    }
    if (vti) {
      if (grid_pvd_) {
        char name[64];
        std::snprintf(name, sizeof name, "grid_%05d.vti", vti_index_);
        viz::write_grid_vti(opt_.out_dir / "grid" / name, f, t);
        grid_pvd_->add(t, std::string("grid/") + name);
      }
      ++vti_index_;
      next_vti_ = vti_index_ * cc.grid.vti_interval;
    }
    output_wall_ += now_s() - t0;
  }
  flush_series(final);
}

// HDF5 series are flushed at most once a wall-clock second (and at the end): a run killed
// at any moment keeps every sample up to its last flush.
void CaseRun::flush_series(bool force) {
  const double now = now_s();
  if (!force && now - last_flush_wall_ < 1.0) return;
  const double t0 = now;
  if (gauge_rec_) gauge_rec_->flush();
  if (grid_rec_) grid_rec_->flush();
  last_flush_wall_ = now_s();
  output_wall_ += last_flush_wall_ - t0;
}

void CaseRun::record_front() {
  double x_front = -1e300;
  const sph::Particles& P = sim_->particles();
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) x_front = std::max(x_front, P.x[a]);
  front_.t.push_back(sim_->time());
  front_.y.push_back(x_front);
  front_log_.row("%.6f,%.6f", sim_->time(), x_front);
  next_front_ = front_.t.size() * cfg_.output.front_interval;
}

void CaseRun::record_diagnostics() {
  const cases::Geometry& g = cfg_.geometry;
  DiagnosticsRow row{sim_->time(), sim_->last_dt(), sim_->steps(), sim_->diagnostics(g.bed_min()), 0.0,
                     cases::count_outside_tank(sim_->particles(), g)};
  const sph::Particles& P = sim_->particles();
  const double reach = 1.5 * cfg_.solver.dx, rho0 = cfg_.solver.rho0, grav = cfg_.solver.g;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::fluid) continue;
    const double above = P.z[a] - g.bed_z(P.x[a]);
    if (above >= reach) continue;
    sum += sim_->eos().pressure(P.rho[a]) + rho0 * grav * above;
    ++n;
  }
  row.p_bed = n ? sum / n : 0.0;
  outside_max_ = std::max(outside_max_, row.outside_tank);
  diag_.push_back(row);
  const sph::Diagnostics& d = row.d;
  diag_log_.row("%.6f,%lld,%.4e,%.9e,%.9e,%.9e,%.9e,%.6e,%zu,%zu,%.6e", row.t, static_cast<long long>(row.steps),
                row.dt, d.kinetic, d.potential, d.internal, d.total(), d.u_max, d.lost, row.outside_tank, row.p_bed);
  next_diag_ = diag_.size() * cfg_.output.diagnostics_interval;
}

void CaseRun::report_progress(double wall_s, bool final) {
  if (!opt_.progress) return;
  const double t = sim_->time(), frac = std::min(1.0, t / cfg_.t_end);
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

RunResult CaseRun::run() {
  set_up();
  RunResult r;
  r.start = sim_->diagnostics(cfg_.geometry.bed_min());
  const std::size_t n_total = sim_->particles().size();
  r.walls = sim_->particles().count(sph::Kind::wall);
  r.fluid = n_total - r.walls;
  write_output();
  if (cfg_.output.front_interval > 0) record_front();
  record_diagnostics();

  const double t0 = now_s();
  output_wall_ = 0;
  sample_coupling(false);
  double last_progress = 0;
  // a step this much below the resting one means the run has blown up
  const double dt_floor = 1e-4 * estimate_dt(cfg_);
  while (sim_->time() < cfg_.t_end - 1e-12) {
    if (opt_.stop && *opt_.stop) { r.status = "interrupted"; break; }
    sim_->step();
    if (!(sim_->last_dt() > dt_floor)) {
      char why[160];
      std::snprintf(why, sizeof why, "failed: time step %.3g s collapsed (blow-up) at t = %.6g s, step %lld",
                    sim_->last_dt(), sim_->time(), static_cast<long long>(sim_->steps()));
      r.status = why;
      break;
    }
    if (cfg_.output.front_interval > 0 && sim_->time() >= next_front_) record_front();
    if (sim_->time() >= next_diag_ - 1e-12) record_diagnostics();
    if (sim_->time() >= next_output_ - 1e-12) write_output();
    sample_coupling(false);
    const double wall = now_s() - t0;
    if (wall - last_progress > 0.5) { report_progress(wall, false); last_progress = wall; }
  }
  flush_series(true);
  r.wall_s = now_s() - t0;
  r.output_wall_s = output_wall_;
  if (coupler_) r.coupling_wall_s = coupler_->wall_s();
  r.grid_samples = grid_samples_;
  r.gauge_samples = gauge_samples_;
  report_progress(r.wall_s, true);

  r.end = sim_->diagnostics(cfg_.geometry.bed_min());
  r.steps = sim_->steps();
  r.settle_steps = settle_steps_;
  r.force_evaluations = sim_->force_evaluations();
  r.particles = n_total;
  r.lost = r.end.lost;
  r.outside_tank_max = std::max(outside_max_, cases::count_outside_tank(sim_->particles(), cfg_.geometry));
#ifdef _OPENMP
  r.threads = omp_get_max_threads();
#endif
  r.mass_drift = (r.end.mass - r.start.mass) / r.start.mass;
  r.energy_drift = (r.end.total() - r.start.total()) / std::max(1e-300, std::abs(r.start.total()));
  r.front = front_;
  r.diagnostics = diag_;
  if (r.completed() && r.end.fluid == 0) r.status = "failed: every fluid particle left the domain";
  diag_log_.close();
  front_log_.close();
  if (gauge_rec_) gauge_rec_->close();
  if (grid_rec_) grid_rec_->close();
  if (!opt_.out_dir.empty()) write_summary(r);
  return r;
}

void CaseRun::write_summary(const RunResult& r) const {
  nlohmann::json j;
  j["case"] = cfg_.name;
  j["status"] = r.status;
  j["case_file"] = std::filesystem::absolute(cfg_.file).string();
  j["scheme"] = sim_->scheme().description();
  j["t_end_s"] = sim_->time();
  j["wall_time_s"] = r.wall_s;
  j["steps"] = r.steps;
  j["settle"] = {{"simulated_s", cfg_.settle}, {"steps", r.settle_steps}};
  j["force_evaluations_per_step"] = 2;
  j["particles"] = {{"fluid", r.fluid}, {"walls", r.walls}, {"total", r.particles}};
  j["particle_steps_per_s"] = r.particle_steps_per_s();
  j["force_evaluations_per_s"] = r.force_evaluations_per_s();
  j["threads"] = r.threads;
  j["mass_drift"] = r.mass_drift;
  j["energy"] = {{"start_J_per_m", r.start.total()}, {"end_J_per_m", r.end.total()}, {"drift", r.energy_drift},
                 {"kinetic_end_J_per_m", r.end.kinetic}};
  j["particles_lost"] = r.lost;
  j["fluid_outside_tank_max"] = r.outside_tank_max;
  j["max_speed_end_m_per_s"] = r.end.u_max;
  if (!r.front.t.empty()) j["front_file"] = "front.csv";
  if (pvd_) j["particles_pvd"] = "particles.pvd";
  if (coupler_) {
    j["coupling"] = {{"wall_s", r.coupling_wall_s},
                     {"fraction_of_solver", r.coupling_fraction()},
                     {"grid_samples", r.grid_samples},
                     {"gauge_samples", r.gauge_samples}};
    if (gauge_rec_) j["gauges_file"] = "gauges.h5";
    if (grid_rec_) j["grid_file"] = "grid.h5";
    if (grid_pvd_) j["grid_pvd"] = "grid.pvd";
  }
  j["output_wall_s"] = r.output_wall_s;
  j["diagnostics_file"] = "diagnostics.csv";
  viz::write_atomically(opt_.out_dir / "summary.json", j.dump(2) + "\n");
}

}  // namespace surfsph::app
