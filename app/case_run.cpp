#include "app/case_run.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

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

#include "analysis/overturn.hpp"
#include "cases/geometry.hpp"
#include "cases/standing_wave.hpp"
#include "grid/series_file.hpp"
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
  e.force_evaluations = double(sph::evaluations_per_step(c.solver.integrator)) * e.steps * double(e.fluid + e.walls);
  e.rate = expected_rate(c.solver);
  e.wall_s = e.force_evaluations / e.rate;
  return e;
}

// Calibrated on this machine's 2 cores (2026-12-13 evening, the AVX2 neighbour list): the 80 k
// dam break (8.3-9.1 M/s) for the plain scheme, `surfsph-bench terms` for diffusion and XSPH,
// the 10 mm flume's first 0.4 s (5.5-6.4 M/s) for SPS, which costs more there than in the dam break.
double expected_rate(const sph::SolverConfig& s) {
  double rate = 8.5e6;
  if (s.density == sph::DensityTreatment::molteni2009 || s.density == sph::DensityTreatment::fourtakas2019) rate *= 0.96;
  if (s.xsph_eps > 0) rate *= 0.89;
  if (s.viscosity == sph::ViscosityType::laminar_sps) rate *= 0.72;
  return rate;
}

void ensure_writable(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputFolderError("output folder " + dir.string() + ": cannot be created: " + ec.message());
  const std::filesystem::path probe = dir / ".surfsph-write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw OutputFolderError("output folder " + dir.string() + ": not writable: " + std::strerror(errno));
  const char text[] = "surfsph checks that this folder takes files\n";
  const bool ok = ::write(fd, text, sizeof text - 1) == ssize_t(sizeof text - 1) && ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  std::filesystem::remove(probe, ec);
  if (!ok) throw OutputFolderError("output folder " + dir.string() + ": cannot write: " + std::strerror(err));
  const auto space = std::filesystem::space(dir, ec);
  if (!ec && space.available < (std::uintmax_t(16) << 20))
    throw OutputFolderError("output folder " + dir.string() + ": only " + std::to_string(space.available >> 10) + " KiB free");
}

namespace {
const char* kAbsorptionHeader = "t_s,paddle_x_m,offset_m,u_corr_m_per_s,eta_measured_m,eta_target_m,error_filtered_m,error_mean_m";
}  // namespace

CaseRun::CaseRun(cases::CaseConfig cfg, RunOptions opt) : cfg_(std::move(cfg)), opt_(std::move(opt)) {
  const std::string& f = opt_.fault;
  if (f.empty()) return;
  long long a = 0, b = 0;
  if (std::sscanf(f.c_str(), "kill-in-checkpoint:%lld", &a) == 1) fault_.kill_in_checkpoint = int(a);
  else if (std::sscanf(f.c_str(), "kill-in-output:%lld", &a) == 1) fault_.kill_in_output = int(a);
  else if (std::sscanf(f.c_str(), "zero-density:%lld", &a) == 1) fault_.zero_density_step = a;
  else if (std::sscanf(f.c_str(), "throw-out:%lld:%lld", &a, &b) == 2) { fault_.throw_out_step = a; fault_.throw_out_count = int(b); }
  else throw cases::CaseError("SURFSPH_FAULT='" + f + "': not a known fault");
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
    const cases::TurbulenceConfig& tc = cfg_.turbulence;
    if (tc.grid) phase_.emplace(coupler_->grid_spec().nodes(), tc.bins, tc.period, tc.start);
  }
  std::vector<double> paddle_state;
  if (opt_.resume) {
    Checkpoint& c = *opt_.resume;
    paddle_state = std::move(c.paddle_state);
    sim_->restore(std::move(c.particles), c.time, c.steps, c.last_dt);
    progress_ = c.progress;
    ++progress_.segments;
    if (phase_) phase_->restore(progress_.phase_sums, std::size_t(progress_.phase_samples));
    if (!opt_.out_dir.empty()) resume_outputs(progress_);
    opt_.resume.reset();
  } else {
    if (!opt_.out_dir.empty()) set_up_outputs();
    settle();
    if (cfg_.initial.standing_wave && settle_failure_.empty()) start_standing_wave();
  }
  if (cfg_.wavemaker.enabled) {
    const cases::WavemakerConfig& w = cfg_.wavemaker;
    const sph::PistonMotion target = cases::paddle_motion(w, cfg_.solver.g);
    if (!w.absorption) {
      sim_->set_paddle(target);
    } else {
      const sph::AbsorptionParams a{w.depth, cfg_.solver.g, w.absorption_filter_time, w.absorption_drift_time, w.absorption_max_offset,
                                    std::max(1, int(std::lround(w.period / w.absorption_interval)))};
      sph::Paddle paddle(target, a);
      if (!paddle_state.empty()) paddle.restore(paddle_state);
      sim_->set_paddle(paddle);
      absorption_target_ = sph::TargetWave::make(w.period, w.height, w.depth, cfg_.solver.g, w.second_order, w.ramp_periods);
      absorption_projector_.emplace(cfg_.solver.kernel, cfg_.solver.h, cfg_.coupling.complete_kernel_sum, cfg_.coupling.interior);
      next_absorption_ = double(paddle.state().updates + 1) * w.absorption_interval;
      // absorption.csv continues: its calibration row at t = 0 and one row per update
      if (!paddle_state.empty() && !opt_.out_dir.empty())
        absorption_log_ = CsvLog::resume(opt_.out_dir / "absorption.csv", kAbsorptionHeader, std::size_t(paddle.state().updates + 1));
    }
  }
}

// [wavemaker] absorption: the surface at the gauge in front of the paddle (eta_kernel, as the
// gauges read it) against the target wave there; at t = 0 it calibrates the gauge's zero.
void CaseRun::update_absorption(bool calibrate) {
  const double t0 = now_s();
  sph::Paddle& p = *sim_->paddle();
  const cases::WavemakerConfig& w = cfg_.wavemaker;
  const double t = sim_->time(), x = p.position(t) + w.absorption_gauge;
  const double level = coupling::surface_level_at(*absorption_projector_, coupling::particle_source(sim_->particles(), sim_->current_cells()),
                                                  x, cfg_.geometry.bed_z(x), cfg_.still_water_level + w.depth, cfg_.solver.dx);
  const double target = absorption_target_.eta(w.absorption_gauge, t);
  if (calibrate) {
    p.calibrate(std::isfinite(level) ? level : cfg_.still_water_level);
  } else {
    if (std::isfinite(level)) p.update(t, level, target);  // a dry column (a blow-up) keeps the last correction
    next_absorption_ = double(p.state().updates + 1) * w.absorption_interval;
  }
  const sph::Paddle::State& st = p.state();
  absorption_log_.row("%.6f,%.7f,%.7f,%.7f,%.7f,%.7f,%.6e,%.6e", t, p.position(t), p.offset(t), st.u_corr, level - st.reference, target,
                      st.filtered, st.mean);
  absorption_wall_ += now_s() - t0;
}

namespace {
const char* kDiagnosticsHeader =
    "t_s,step,dt_s,kinetic_J_per_m,potential_J_per_m,internal_J_per_m,total_J_per_m,u_max_m_per_s,lost,outside_tank,p_bed_Pa";
const char* kFrontHeader = "t_s,x_front_m";
const char* kLostHeader = "id,t_s,x_m,z_m,u_m_per_s,w_m_per_s";
std::string probe_header(const coupling::ProbesConfig& c) {
  std::string h = "t_s";
  for (const coupling::ProbeSpec& p : c.probes) h += "," + p.name + "_Pa";
  return h;
}
}  // namespace

void CaseRun::set_up_outputs() {
  // the case as run (the file with any --set overrides), beside its outputs
  if (!cfg_.effective_toml.empty()) {
    std::string head = "# " + cfg_.file.string() + " as run by surfsph";
    for (const std::string& o : cfg_.overrides) head += ", --set " + o;
    viz::write_atomically(opt_.out_dir / "case.toml", head + "\n" + cfg_.effective_toml);
  }
  std::error_code ec;
  std::filesystem::remove(opt_.out_dir / "checkpoint.h5", ec);  // an earlier run's: never continue it by mistake
  if (cfg_.output.particles) pvd_.emplace(opt_.out_dir / "particles.pvd");
  diag_log_ = CsvLog(opt_.out_dir / "diagnostics.csv", kDiagnosticsHeader);
  lost_log_ = CsvLog(opt_.out_dir / "lost.csv", kLostHeader);
  if (cfg_.output.front_interval > 0) front_log_ = CsvLog(opt_.out_dir / "front.csv", kFrontHeader);
  if (cfg_.breaking.enabled) breaking_log_ = CsvLog(opt_.out_dir / "breaking.csv", kBreakingHeader);
  if (!cfg_.probes.probes.empty()) probe_log_ = CsvLog(opt_.out_dir / "pressure.csv", probe_header(cfg_.probes));
  if (cfg_.wavemaker.absorption) absorption_log_ = CsvLog(opt_.out_dir / "absorption.csv", kAbsorptionHeader);
  if (coupler_) {
    const coupling::CouplingConfig& cc = cfg_.coupling;
    if (coupler_->has_gauges()) gauge_rec_.emplace(opt_.out_dir / "gauges.h5", *coupler_, cfg_.name);
    if (cc.grid.enabled && cc.grid.interval > 0) grid_rec_.emplace(opt_.out_dir / "grid.h5", *coupler_, cfg_.name);
    if (cc.grid.enabled && cc.grid.vti_interval > 0) {
      std::filesystem::create_directories(opt_.out_dir / "grid");
      grid_pvd_.emplace(opt_.out_dir / "grid.pvd");
    }
  }
}

namespace {
// A series file continued from a checkpoint: its first `rows` samples are copied into a
// fresh file (an HDF5 file whose writer was killed cannot be reopened for writing). The
// old file is kept as FILE.restart until the copy is complete, so a kill during the copy
// loses nothing either.
template <class Recorder>
void resume_series(std::optional<Recorder>& rec, const std::filesystem::path& file, const coupling::Coupler& c,
                   const std::string& name, std::int64_t rows) {
  const std::filesystem::path old = file.string() + ".restart";
  if (!std::filesystem::exists(old)) {
    if (!std::filesystem::exists(file)) throw CheckpointError("cannot continue: " + file.string() + " is missing");
    std::filesystem::rename(file, old);
  }
  {
    const grid::SeriesReader reader(old);
    rec.emplace(file, c, name);
    rec->replay(reader, static_cast<std::size_t>(rows));
    rec->flush();
  }
  std::filesystem::remove(old);
}

std::vector<std::pair<double, std::string>> pvd_members(const std::vector<double>& t, const char* folder, const char* stem,
                                                         const char* ext) {
  std::vector<std::pair<double, std::string>> m;
  for (std::size_t i = 0; i < t.size(); ++i) {
    char name[96];
    std::snprintf(name, sizeof name, "%s/%s_%05zu.%s", folder, stem, i, ext);
    m.emplace_back(t[i], name);
  }
  return m;
}
}  // namespace

void CaseRun::resume_outputs(const RunProgress& p) {
  const std::filesystem::path& out = opt_.out_dir;
  std::error_code ec;
  std::filesystem::remove(out / "checkpoint.h5.tmp", ec);  // a checkpoint the kill interrupted
  if (!cfg_.effective_toml.empty()) {
    std::string head = "# " + cfg_.file.string() + " as continued by surfsph (segment " + std::to_string(p.segments) + ")";
    for (const std::string& o : cfg_.overrides) head += ", --set " + o;
    viz::write_atomically(out / "case.toml", head + "\n" + cfg_.effective_toml);
  }
  if (cfg_.output.particles) {
    pvd_.emplace(out / "particles.pvd");
    pvd_->restore(pvd_members(p.particle_pvd_t, "particles", "particles", "vtu"));
  }
  diag_log_ = CsvLog::resume(out / "diagnostics.csv", kDiagnosticsHeader, p.diagnostics.size());
  lost_log_ = CsvLog::resume(out / "lost.csv", kLostHeader, std::size_t(p.lost_rows));
  if (cfg_.output.front_interval > 0) front_log_ = CsvLog::resume(out / "front.csv", kFrontHeader, p.front.size());
  const std::size_t breaking_rows = p.breaking_rows.size() / kBreakingColumns;
  if (cfg_.breaking.enabled) breaking_log_ = CsvLog::resume(out / "breaking.csv", kBreakingHeader, breaking_rows);
  const std::size_t probe_rows = cfg_.probes.probes.empty() ? 0 : p.probe_rows.size() / (cfg_.probes.probes.size() + 1);
  if (!cfg_.probes.probes.empty()) probe_log_ = CsvLog::resume(out / "pressure.csv", probe_header(cfg_.probes), probe_rows);
  if (coupler_) {
    const coupling::CouplingConfig& cc = cfg_.coupling;
    if (coupler_->has_gauges()) resume_series(gauge_rec_, out / "gauges.h5", *coupler_, cfg_.name, p.gauge_samples);
    if (cc.grid.enabled && cc.grid.interval > 0) resume_series(grid_rec_, out / "grid.h5", *coupler_, cfg_.name, p.grid_samples);
    if (cc.grid.enabled && cc.grid.vti_interval > 0) {
      grid_pvd_.emplace(out / "grid.pvd");
      grid_pvd_->restore(pvd_members(p.grid_pvd_t, "grid", "grid", "vti"));
    }
  }
  // the schedule continues from the counts
  next_output_ = p.output_index * cfg_.output_interval;
  next_diag_ = p.diagnostics.size() * cfg_.output.diagnostics_interval;
  next_front_ = p.front.size() * cfg_.output.front_interval;
  next_breaking_ = breaking_rows * cfg_.breaking.interval;
  next_probe_ = probe_rows * cfg_.probes.interval;
  next_gauge_ = p.gauge_samples * cfg_.coupling.gauges.interval;
  next_grid_ = p.grid_samples * cfg_.coupling.grid.interval;
  next_vti_ = p.vti_index * cfg_.coupling.grid.vti_interval;
  lost_total_ = std::size_t(p.lost_rows);
}

void CaseRun::settle() {
  if (cfg_.settle <= 0) return;
  // relax the lattice start with damped velocities, u <- u exp(-dt/tau), then start the clock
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
      settle_failure_ = "failed: while settling: " + check_guards(rep);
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

// [initial] standing_wave: the fluid takes the linear wave's velocities (flat surface, t = 0).
void CaseRun::start_standing_wave() {
  const cases::StandingWave wave = cases::standing_wave(cfg_);
  sph::Particles& P = sim_->particles();
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) wave.velocity(P.x[a], P.z[a], 0.0, P.u[a], P.w[a]);
}

void CaseRun::write_output() {
  const double t0 = now_s();
  if (pvd_) {
    const bool vort = std::find(cfg_.output.particle_fields.begin(), cfg_.output.particle_fields.end(), "vorticity") !=
                      cfg_.output.particle_fields.end();
    if (vort) sim_->vorticity(vorticity_);
    char name[64];
    std::snprintf(name, sizeof name, "particles_%05d.vtu", progress_.output_index);
    std::filesystem::create_directories(opt_.out_dir / "particles");
    viz::write_particles_vtu(opt_.out_dir / "particles" / name, sim_->particles(), sim_->eos(), sim_->time(),
                             {cfg_.output.particle_fields, vort ? &vorticity_ : nullptr, cfg_.solver.dx});
    // the tests' "kill-in-output": the .vtu written, the .pvd not yet
    if (progress_.output_index == fault_.kill_in_output) std::raise(SIGKILL);
    pvd_->add(sim_->time(), std::string("particles/") + name);
  }
  progress_.particle_pvd_t.push_back(sim_->time());
  ++progress_.output_index;
  next_output_ = progress_.output_index * cfg_.output_interval;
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
    ++progress_.gauge_samples;
    next_gauge_ = progress_.gauge_samples * cc.gauges.interval;
  }
  const bool h5 = cc.grid.enabled && cc.grid.interval > 0 && t >= next_grid_ - eps;
  const bool vti = cc.grid.enabled && cc.grid.vti_interval > 0 && t >= next_vti_ - eps;
  const cases::TurbulenceConfig& tc = cfg_.turbulence;
  const bool phase = phase_ && t >= tc.start + progress_.phase_samples * tc.period / tc.bins - eps;
  if (h5 || vti || phase) {
    const grid::NodeFields& f = coupler_->sample_grid(*sim_);
    if (phase) {
      const double ta = now_s();
      phase_->add(t, f.at("u").values.data(), f.at("w").values.data(), f.at("vorticity").values.data());
      ++progress_.phase_samples;
      accumulate_wall_ += now_s() - ta;
    }
    const double t0 = now_s();
    if (h5) {
      if (grid_rec_) grid_rec_->record(t, f);
      ++progress_.grid_samples;
      next_grid_ = progress_.grid_samples * cc.grid.interval;
    }
    if (vti) {
      if (grid_pvd_) {
        char name[64];
        std::snprintf(name, sizeof name, "grid_%05d.vti", progress_.vti_index);
        viz::write_grid_vti(opt_.out_dir / "grid" / name, f, t);
        grid_pvd_->add(t, std::string("grid/") + name);
      }
      progress_.grid_pvd_t.push_back(t);
      ++progress_.vti_index;
      next_vti_ = progress_.vti_index * cc.grid.vti_interval;
    }
    output_wall_ += now_s() - t0;
  }
  flush_series(final);
}

// HDF5 series are flushed 1 s, 2 s, 4 s, ... of wall time apart, then every 5 minutes, and
// at every checkpoint and at the end: a run killed at any moment keeps every sample up to
// its last flush. Why not more often: in SWMR mode HDF5 never reuses freed file space, so
// each flush leaks the partly filled chunks it writes (flushing once a second made a
// 10 mm flume's gauges.h5 3.5 GB for about 50 MB of data).
void CaseRun::flush_series(bool force) {
  const double now = now_s();
  if (!force && now - last_flush_wall_ < flush_gap_s_) return;
  if (!force) flush_gap_s_ = std::min(2.0 * flush_gap_s_, 300.0);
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
  progress_.front.t.push_back(sim_->time());
  progress_.front.y.push_back(x_front);
  front_log_.row("%.6f,%.6f", sim_->time(), x_front);
  next_front_ = progress_.front.size() * cfg_.output.front_interval;
}

// [breaking]: the overturn of the fluid in the window (analysis/overturn.hpp), one row of
// breaking.csv; `surfsph waves` groups the rows into each wave's plunge and touchdown.
void CaseRun::record_breaking() {
  const cases::BreakingConfig& b = cfg_.breaking;
  analysis::OverturnOptions o;
  o.x0 = b.window[0], o.x1 = b.window[1], o.z0 = b.window[2], o.z1 = b.window[3];
  o.cell = b.cell;
  o.seed_level = cfg_.still_water_level;
  o.min_gap = b.min_gap, o.min_columns = b.min_columns, o.min_pocket = b.min_pocket;
  const sph::Particles& P = sim_->particles();
  std::vector<double> x, z;  // the fluid over the window's columns (the last one's whole width)
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid && P.x[a] >= o.x0 && P.x[a] < o.x1 + o.cell) x.push_back(P.x[a]), z.push_back(P.z[a]);
  const analysis::Overturn r = analysis::detect_overturn(x, z, o);
  const double row[kBreakingColumns] = {sim_->time(), double(r.overhung_columns), r.toe_x, r.tip_x, r.tip_z,
                                        double(r.pocket_cells), r.pocket_x, r.crest_x, r.crest_z};
  std::vector<double>& rows = progress_.breaking_rows;
  rows.insert(rows.end(), row, row + kBreakingColumns);
  std::string line;
  char v[32];
  for (std::size_t k = 0; k < kBreakingColumns; ++k) {
    if (k == 1 || k == 5) std::snprintf(v, sizeof v, ",%d", int(row[k]));
    else if (std::isfinite(row[k])) std::snprintf(v, sizeof v, k == 0 ? "%.6f" : ",%.6f", row[k]);
    else std::snprintf(v, sizeof v, ",");  // nothing there (no overturn, no pocket)
    line += v;
  }
  breaking_log_.row("%s", line.c_str());
  next_breaking_ = double(rows.size() / kBreakingColumns) * b.interval;
}

void CaseRun::record_probes() {
  const sph::SolverConfig& s = cfg_.solver;
  // on repulsive walls, what the wall carries (coupling/pressure_probes.hpp)
  const std::vector<double> p = s.wall == sph::WallType::repulsive
                                    ? coupling::probe_wall_loads(cfg_.probes.probes, sim_->particles(), sim_->eos(), s)
                                    : coupling::probe_pressures(cfg_.probes.probes, sim_->particles(), sim_->eos(), s.kernel, s.h);
  std::vector<double>& rows = progress_.probe_rows;
  rows.push_back(sim_->time());
  rows.insert(rows.end(), p.begin(), p.end());
  std::string line;
  char v[32];
  std::snprintf(v, sizeof v, "%.7f", sim_->time());
  line = v;
  for (double x : p) {
    std::snprintf(v, sizeof v, ",%.6g", x);
    line += v;
  }
  probe_log_.row("%s", line.c_str());
  next_probe_ = double(rows.size() / (p.size() + 1)) * cfg_.probes.interval;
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
  progress_.outside_max = std::max(progress_.outside_max, row.outside_tank);
  progress_.diagnostics.push_back(row);
  const sph::Diagnostics& d = row.d;
  diag_log_.row("%.6f,%lld,%.4e,%.9e,%.9e,%.9e,%.9e,%.6e,%zu,%zu,%.6e", row.t, static_cast<long long>(row.steps),
                row.dt, d.kinetic, d.potential, d.internal, d.total(), d.u_max, d.lost, row.outside_tank, row.p_bed);
  next_diag_ = progress_.diagnostics.size() * cfg_.output.diagnostics_interval;
}

void CaseRun::record_lost(const std::vector<sph::LostParticle>& lost) {
  for (const sph::LostParticle& l : lost) {
    lost_log_.row("%u,%.9g,%.9g,%.9g,%.6g,%.6g", l.id, l.t, l.x, l.z, l.u, l.w);
    if (lost_log_) ++progress_.lost_rows;
    if (opt_.progress && lost_total_ < 20)
      std::fprintf(stderr, "[surfsph] particle %u left the domain at t = %.6g s, (x, z) = (%.4g, %.4g) m, (u, w) = (%.3g, %.3g) m/s\n",
                   l.id, l.t, l.x, l.z, l.u, l.w);
    ++lost_total_;
    lost_.push_back(l);
  }
}

// What stops the run as failed after this step ("" to go on).
std::string CaseRun::check_guards(const sph::StepReport& rep) {
  char why[400];
  if (rep.nonfinite > 0) {
    static const char* kinds[] = {"fluid", "wall", "lost"};
    std::snprintf(why, sizeof why,
                  "blow-up: %s = non-finite in step %lld (t = %.6g s) at particle %u (%s, last finite at x = %.6g m, z = %.6g m); "
                  "%zu particles non-finite",
                  rep.bad_field, static_cast<long long>(sim_->steps()), sim_->time(), rep.bad_id,
                  kinds[static_cast<int>(rep.bad_kind)], rep.bad_x, rep.bad_z, rep.nonfinite);
    return why;
  }
  if (!(sim_->last_dt() > cfg_.guard.dt_floor * estimate_dt(cfg_))) {
    std::snprintf(why, sizeof why, "blow-up: time step %.3g s collapsed below %.3g of the resting one at t = %.6g s, step %lld",
                  sim_->last_dt(), cfg_.guard.dt_floor, sim_->time(), static_cast<long long>(sim_->steps()));
    return why;
  }
  if (!rep.lost.empty() &&
      double(lost_total_) > cfg_.guard.max_lost_fraction * double(sim_->particles().count(sph::Kind::fluid) + lost_total_)) {
    const sph::LostParticle& l = rep.lost.back();
    std::snprintf(why, sizeof why,
                  "%zu fluid particles left the domain, beyond guard.max_lost_fraction = %.3g (the last: particle %u at t = %.6g s, "
                  "x = %.6g m, z = %.6g m; all in lost.csv)",
                  lost_total_, cfg_.guard.max_lost_fraction, l.id, l.t, l.x, l.z);
    return why;
  }
  return "";
}

void CaseRun::inject_faults() {
  sph::Particles& P = sim_->particles();
  const std::int64_t step = sim_->steps();
  if (step == fault_.zero_density_step) {
    for (std::size_t a = 0; a < P.size(); ++a)
      if (P.kind[a] == sph::Kind::fluid) { P.rho[a] = 0.0; break; }
  }
  if (step == fault_.throw_out_step) {
    int moved = 0;
    for (std::size_t a = 0; a < P.size() && moved < fault_.throw_out_count; ++a)
      if (P.kind[a] == sph::Kind::fluid) { P.x[a] = 1e3; ++moved; }
  }
}

void CaseRun::write_checkpoint(double segment_wall_s) {
  if (opt_.out_dir.empty()) return;
  flush_series(true);  // the series files hold at least the rows the checkpoint counts
  Checkpoint c;
  c.case_toml = cfg_.effective_toml;
  c.time = sim_->time();
  c.last_dt = sim_->last_dt();
  c.steps = sim_->steps();
  c.particles = sim_->particles();
  if (absorption_projector_) c.paddle_state = sim_->paddle()->state_values();
  c.progress = progress_;
  c.progress.wall_s += segment_wall_s;
  c.progress.output_wall_s += output_wall_;
  if (phase_) c.progress.phase_sums = phase_->sums();
  if (coupler_) c.progress.coupling_wall_s += coupler_->wall_s();
  ++checkpoints_written_;
  std::function<void()> midway;
  if (checkpoints_written_ == fault_.kill_in_checkpoint) midway = [] { std::raise(SIGKILL); };
  app::write_checkpoint(opt_.out_dir / "checkpoint.h5", c, midway);
  last_checkpoint_wall_ = now_s();
  last_checkpoint_step_ = sim_->steps();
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

RunResult CaseRun::run() {
  set_up();
  RunResult r;
  const bool fresh = progress_.segments == 1;
  if (fresh) progress_.start = sim_->diagnostics(cfg_.geometry.bed_min());
  r.start = progress_.start;
  const std::size_t n_total = sim_->particles().size();
  r.walls = sim_->particles().count(sph::Kind::wall);
  r.fluid = n_total - r.walls;

  const double t0 = now_s();
  last_checkpoint_wall_ = t0;
  segment_t0_ = sim_->time();
  output_wall_ = 0;
  double last_progress = 0;
  const cases::CheckpointConfig& ck = cfg_.checkpoint;
  if (!settle_failure_.empty()) {
    r.status = settle_failure_;
    last_checkpoint_step_ = sim_->steps();  // keep the (unsettled) state out of any checkpoint
  }
  try {
    if (!settle_failure_.empty()) throw SettleStopped{};
    if (fresh) {  // the t = 0 outputs (a continued run has them already)
      write_output();
      if (cfg_.output.front_interval > 0) record_front();
      if (cfg_.breaking.enabled) record_breaking();
      if (!cfg_.probes.probes.empty()) record_probes();
      record_diagnostics();
      sample_coupling(false);
      if (absorption_projector_) update_absorption(true);
    }
    while (sim_->time() < cfg_.t_end - 1e-12) {
      if (opt_.stop && *opt_.stop) { r.status = "interrupted"; break; }
      inject_faults();
      const sph::StepReport& rep = sim_->step();
      record_lost(rep.lost);
      if (const std::string why = check_guards(rep); !why.empty()) {
        if (rep.nonfinite > 0) sim_->rollback();  // keep the last good state for the checkpoint
        r.status = "failed: " + why;
        break;
      }
      if (absorption_projector_ && sim_->time() >= next_absorption_ - 1e-12) update_absorption(false);
      if (cfg_.output.front_interval > 0 && sim_->time() >= next_front_) record_front();
      if (cfg_.breaking.enabled && sim_->time() >= next_breaking_) record_breaking();
      if (!cfg_.probes.probes.empty() && sim_->time() >= next_probe_) record_probes();
      if (sim_->time() >= next_diag_ - 1e-12) record_diagnostics();
      if (sim_->time() >= next_output_ - 1e-12) write_output();
      sample_coupling(false);
      const double now = now_s(), wall = now - t0;
      retune(now);
      if ((ck.interval_steps > 0 && sim_->steps() % ck.interval_steps == 0) ||
          (ck.interval_minutes > 0 && now - last_checkpoint_wall_ >= 60.0 * ck.interval_minutes))
        write_checkpoint(wall);
      if (wall - last_progress > 0.5) { report_progress(wall, false); last_progress = wall; }
    }
  } catch (const SettleStopped&) {
  } catch (const std::exception& e) {  // an output failed (full disk, folder gone): stop, keep what can be kept
    r.status = std::string("failed: ") + e.what();
  }
  try {
    flush_series(true);
  } catch (const std::exception& e) {
    if (r.completed()) r.status = std::string("failed: ") + e.what();
  }
  const double segment_wall = now_s() - t0;
  r.checkpoint = "";
  if (!opt_.out_dir.empty() && sim_->steps() != last_checkpoint_step_) {
    try {
      write_checkpoint(segment_wall);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[surfsph] %s\n", e.what());
      if (r.completed()) r.status = std::string("failed: ") + e.what();
    }
  }
  if (last_checkpoint_step_ >= 0 && settle_failure_.empty()) r.checkpoint = (opt_.out_dir / "checkpoint.h5").string();
  r.wall_s = progress_.wall_s + segment_wall + (settle_failure_.empty() ? 0.0 : settle_wall_);
  r.output_wall_s = progress_.output_wall_s + output_wall_;
  r.coupling_wall_s = progress_.coupling_wall_s + (coupler_ ? coupler_->wall_s() : 0.0);
  r.grid_samples = progress_.grid_samples;
  r.gauge_samples = progress_.gauge_samples;
  r.segments = progress_.segments;
  r.lost_particles = lost_;
  report_progress(segment_wall, true);

  r.end = sim_->diagnostics(cfg_.geometry.bed_min());
  r.steps = sim_->steps();
  r.settle_steps = progress_.settle_steps;
  r.force_evaluations = sim_->force_evaluations();
  r.particles = n_total;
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
  if (r.completed() && r.end.fluid == 0) r.status = "failed: every fluid particle left the domain";
  r.accumulate_wall_s = accumulate_wall_;
  r.phase_samples = progress_.phase_samples;
  try {
    if (phase_ && !opt_.out_dir.empty()) write_turbulence_fields();
    diag_log_.close();
    front_log_.close();
    breaking_log_.close();
    probe_log_.close();
    lost_log_.close();
    absorption_log_.close();
    if (gauge_rec_) gauge_rec_->close();
    if (grid_rec_) grid_rec_->close();
    if (!opt_.out_dir.empty()) write_summary(r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[surfsph] %s\n", e.what());
    if (r.completed()) r.status = std::string("failed: ") + e.what();
  }
  return r;
}

// turbulence.pvd over one period (one .vti per phase bin, at the bin's phase time) and
// turbulence/mean.vti (period means), from the online sums so far.
void CaseRun::write_turbulence_fields() {
  const cases::TurbulenceConfig& tc = cfg_.turbulence;
  analysis::EnsembleOptions opt;
  opt.blocks_per_period = tc.bins;
  opt.transverse_factor = tc.transverse_factor;
  opt.rho = cfg_.solver.rho0;
  const grid::GridSpec& spec = coupler_->grid_spec();
  const std::filesystem::path dir = opt_.out_dir / "turbulence";
  std::filesystem::create_directories(dir);
  auto write = [&](int bin, const std::filesystem::path& file, double time) {
    const analysis::PhaseAccumulator::Fields a = phase_->fields(bin, opt);
    grid::NodeFields f;
    f.spec = spec;
    f.state.assign(spec.nodes(), grid::NodeState::dry);
    for (std::size_t n = 0; n < spec.nodes(); ++n)
      if (a.count[n] > 0) f.state[n] = grid::NodeState::interior;
    const std::pair<const char*, const std::vector<double>*> fields[] = {
        {"vorticity_ens", &a.omega_ens}, {"k_ens", &a.k},          {"tau_nx", &a.tau_nx}, {"tau_nz", &a.tau_nz},
        {"tau_ss", &a.tau_ss},           {"u_ens", &a.u_ens},      {"w_ens", &a.w_ens},   {"samples", &a.count}};
    const char* units[] = {"1/s", "m^2/s^2", "Pa", "Pa", "Pa", "m/s", "m/s", "1"};
    int i = 0;
    for (const auto& [name, v] : fields)
      f.add(name, units[i++]).values = Eigen::Map<const Eigen::ArrayXd>(v->data(), Eigen::Index(v->size()));
    viz::write_grid_vti(file, f, time);
  };
  viz::PvdCollection pvd(opt_.out_dir / "turbulence.pvd");
  std::vector<std::pair<double, std::string>> members;
  for (int k = 0; k < tc.bins; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "phase_%03d.vti", k);
    const double t = (k + 0.5) * tc.period / tc.bins;
    write(k, dir / name, t);
    members.emplace_back(t, std::string("turbulence/") + name);
  }
  pvd.restore(members);
  write(-1, dir / "mean.vti", 0.0);
}

void CaseRun::write_summary(const RunResult& r) const {
  nlohmann::json j;
  j["case"] = cfg_.name;
  j["status"] = r.status;
  j["case_file"] = std::filesystem::absolute(cfg_.file).string();
  j["scheme"] = sim_->scheme().description();
  j["integrator"] = sph::integrator_name(cfg_.solver.integrator);
  j["t_end_s"] = sim_->time();
  j["wall_time_s"] = r.wall_s;
  j["segments"] = r.segments;
  if (!r.checkpoint.empty()) j["checkpoint_file"] = "checkpoint.h5";
  j["steps"] = r.steps;
  j["settle"] = {{"simulated_s", cfg_.settle}, {"steps", r.settle_steps}};
  j["force_evaluations_per_step"] = r.steps > 0 ? double(r.force_evaluations) / double(r.steps) : 0.0;
  j["force_limited_fraction"] = sim_->force_limited_fraction();  // steps bound by sqrt(h/|a|), not by sound and viscosity
  j["particles"] = {{"fluid", r.fluid}, {"walls", r.walls}, {"total", r.particles}};
  j["particle_steps_per_s"] = r.particle_steps_per_s();
  j["force_evaluations_per_s"] = r.force_evaluations_per_s();
  j["threads"] = r.threads;
  if (!r.thread_counts.empty()) {  // the thread tuner's: the counts tried, and where the wall time went
    nlohmann::json tt = nlohmann::json::array();
    for (std::size_t i = 0; i < r.thread_counts.size(); ++i) tt.push_back({{"threads", r.thread_counts[i]}, {"wall_s", r.thread_wall_s[i]}});
    j["thread_tuner"] = tt;
  }
  j["mass_drift"] = r.mass_drift;
  j["energy"] = {{"start_J_per_m", r.start.total()}, {"end_J_per_m", r.end.total()}, {"drift", r.energy_drift},
                 {"kinetic_end_J_per_m", r.end.kinetic}};
  j["particles_lost"] = r.lost;
  j["lost_file"] = "lost.csv";
  j["fluid_outside_tank_max"] = r.outside_tank_max;
  j["fluid_put_back_from_walls"] = sim_->put_back_from_walls();  // corrections by boundary.keep_fluid_out (this process)
  j["max_speed_end_m_per_s"] = r.end.u_max;
  if (!r.front.t.empty()) j["front_file"] = "front.csv";
  if (cfg_.breaking.enabled) j["breaking_file"] = "breaking.csv";
  if (!cfg_.probes.probes.empty()) j["pressure_file"] = "pressure.csv";
  if (absorption_projector_) {
    const sph::Paddle::State& st = sim_->paddle()->state();
    j["absorption"] = {{"file", "absorption.csv"}, {"updates", st.updates}, {"clamped_updates", st.clamped_updates},
                       {"max_abs_offset_m", st.max_abs_offset}, {"max_offset_m", cfg_.wavemaker.absorption_max_offset},
                       {"wall_s_this_segment", absorption_wall_}};
  }
  if (pvd_) j["particles_pvd"] = "particles.pvd";
  if (coupler_) {
    j["coupling"] = {{"wall_s", r.coupling_wall_s},
                     {"fraction_of_solver", r.coupling_fraction()},
                     {"grid_samples", r.grid_samples},
                     {"gauge_samples", r.gauge_samples}};
    if (phase_)
      j["turbulence"] = {{"pvd", "turbulence.pvd"},
                         {"mean", "turbulence/mean.vti"},
                         {"samples", r.phase_samples},
                         {"accumulate_wall_s", r.accumulate_wall_s},
                         {"bins", cfg_.turbulence.bins},
                         {"period_s", cfg_.turbulence.period},
                         {"start_s", cfg_.turbulence.start}};
    if (gauge_rec_) j["gauges_file"] = "gauges.h5";
    if (grid_rec_) j["grid_file"] = "grid.h5";
    if (grid_pvd_) j["grid_pvd"] = "grid.pvd";
  }
  j["output_wall_s"] = r.output_wall_s;
  j["diagnostics_file"] = "diagnostics.csv";
  viz::write_atomically(opt_.out_dir / "summary.json", j.dump(2) + "\n");
}

}  // namespace surfsph::app
