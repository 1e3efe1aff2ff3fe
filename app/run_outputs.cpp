#include "app/run_outputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>

#include "app/case_run.hpp"
#include "app/run_absorption.hpp"
#include "grid/series_file.hpp"
#include "grid/wall_clock.hpp"
#include "viz/grid_vti.hpp"
#include "viz/paraview_script.hpp"
#include "viz/particle_vtu.hpp"

namespace surfsph::app {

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
// A series file continued from a checkpoint: its first `rows` samples are copied into a
// fresh file (an HDF5 file whose writer was killed cannot be reopened for writing). The
// old file is kept as FILE.restart until the copy is complete, so a kill during the copy
// loses nothing either.
template <class Recorder>
void resume_series_file(std::optional<Recorder>& rec, const std::filesystem::path& file, const coupling::Coupler& c,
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

// case.toml: the case as run (the file with any --set overrides), beside its outputs.
void write_case_as_run(const cases::CaseConfig& cfg, const std::filesystem::path& dir, const std::string& how) {
  if (cfg.effective_toml.empty()) return;
  std::string head = "# " + cfg.file.string() + " as " + how;
  for (const std::string& o : cfg.overrides) head += ", --set " + o;
  viz::write_atomically(dir / "case.toml", head + "\n" + cfg.effective_toml);
}

// view_in_paraview.py, where the run writes anything ParaView opens.
void write_paraview_script_if_any(const cases::CaseConfig& cfg, const std::filesystem::path& dir) {
  const coupling::CouplingConfig& cc = cfg.coupling;
  if (cfg.output.particles || (cc.grid.enabled && cc.grid.vti_interval > 0)) viz::write_paraview_script(dir);
}
}  // namespace

RunOutputs::RunOutputs(const cases::CaseConfig& cfg, RunProgress& progress, sph::Simulation& sim, coupling::Coupler* coupler,
                       std::filesystem::path dir, const FaultInjection& faults)
    : cfg_(cfg), progress_(progress), sim_(sim), coupler_(coupler), dir_(std::move(dir)), faults_(faults) {
  const cases::TurbulenceConfig& tc = cfg_.turbulence;
  if (coupler_ && tc.grid) {
    phase_.emplace(coupler_->grid_spec().nodes(), tc.bins, tc.period, tc.start);
    if (progress_.segments > 1) phase_->restore(progress_.phase_sums, std::size_t(progress_.phase_samples));
  }
}

void RunOutputs::open_particle_files() {
  write_case_as_run(cfg_, dir_, "run by surfsph");
  write_paraview_script_if_any(cfg_, dir_);
  std::error_code ec;
  std::filesystem::remove(dir_ / "checkpoint.h5", ec);  // an earlier run's: never continue it by mistake
  if (cfg_.output.particles) pvd_.emplace(dir_ / "particles.pvd");
}

void RunOutputs::open_series() {
  if (!coupler_) return;
  const coupling::CouplingConfig& cc = cfg_.coupling;
  if (coupler_->has_gauges()) gauge_rec_.emplace(dir_ / "gauges.h5", *coupler_, cfg_.name);
  if (cc.grid.enabled && cc.grid.interval > 0) grid_rec_.emplace(dir_ / "grid.h5", *coupler_, cfg_.name);
  if (cc.grid.enabled && cc.grid.vti_interval > 0) {
    std::filesystem::create_directories(dir_ / "grid");
    grid_pvd_.emplace(dir_ / "grid.pvd");
  }
}

void RunOutputs::resume_particle_files() {
  const RunProgress& p = progress_;
  std::error_code ec;
  std::filesystem::remove(dir_ / "checkpoint.h5.tmp", ec);  // a checkpoint the kill interrupted
  write_case_as_run(cfg_, dir_, "continued by surfsph (segment " + std::to_string(p.segments) + ")");
  write_paraview_script_if_any(cfg_, dir_);
  if (cfg_.output.particles) {
    pvd_.emplace(dir_ / "particles.pvd");
    pvd_->restore(pvd_members(p.particle_pvd_t, "particles", "particles", "vtu"));
  }
  next_output_ = p.output_index * cfg_.output_interval;
}

void RunOutputs::resume_series() {
  const RunProgress& p = progress_;
  if (coupler_) {
    const coupling::CouplingConfig& cc = cfg_.coupling;
    if (coupler_->has_gauges()) resume_series_file(gauge_rec_, dir_ / "gauges.h5", *coupler_, cfg_.name, p.gauge_samples);
    if (cc.grid.enabled && cc.grid.interval > 0) resume_series_file(grid_rec_, dir_ / "grid.h5", *coupler_, cfg_.name, p.grid_samples);
    if (cc.grid.enabled && cc.grid.vti_interval > 0) {
      grid_pvd_.emplace(dir_ / "grid.pvd");
      grid_pvd_->restore(pvd_members(p.grid_pvd_t, "grid", "grid", "vti"));
    }
  }
  next_gauge_ = p.gauge_samples * cfg_.coupling.gauges.interval;
  next_grid_ = p.grid_samples * cfg_.coupling.grid.interval;
  next_vti_ = p.vti_index * cfg_.coupling.grid.vti_interval;
}

void RunOutputs::write_particles() {
  const double t0 = now_s();
  if (pvd_) {
    const bool vort = std::find(cfg_.output.particle_fields.begin(), cfg_.output.particle_fields.end(), "vorticity") !=
                      cfg_.output.particle_fields.end();
    if (vort) sim_.vorticity(vorticity_);
    char name[64];
    std::snprintf(name, sizeof name, "particles_%05d.vtu", progress_.output_index);
    std::filesystem::create_directories(dir_ / "particles");
    viz::write_particles_vtu(dir_ / "particles" / name, sim_.particles(), sim_.eos(), sim_.time(),
                             {cfg_.output.particle_fields, vort ? &vorticity_ : nullptr, cfg_.solver.dx});
    faults_.after_particle_file(progress_.output_index);  // the .vtu written, the .pvd not yet
    pvd_->add(sim_.time(), std::string("particles/") + name);
  }
  progress_.particle_pvd_t.push_back(sim_.time());
  ++progress_.output_index;
  next_output_ = progress_.output_index * cfg_.output_interval;
  wall_s_ += now_s() - t0;
}

void RunOutputs::sample_grid_and_gauges(bool final) {
  if (!coupler_) return;
  const double t = sim_.time(), eps = 1e-12;
  const coupling::CouplingConfig& cc = coupler_->config();
  if (coupler_->has_gauges() && t >= next_gauge_ - eps) {
    const auto& samples = coupler_->sample_gauges(sim_);
    const double t0 = now_s();
    if (gauge_rec_) gauge_rec_->record(t, samples);
    wall_s_ += now_s() - t0;
    ++progress_.gauge_samples;
    next_gauge_ = progress_.gauge_samples * cc.gauges.interval;
  }
  const bool h5 = cc.grid.enabled && cc.grid.interval > 0 && t >= next_grid_ - eps;
  const bool vti = cc.grid.enabled && cc.grid.vti_interval > 0 && t >= next_vti_ - eps;
  const cases::TurbulenceConfig& tc = cfg_.turbulence;
  const bool phase = phase_ && t >= tc.start + progress_.phase_samples * tc.period / tc.bins - eps;
  if (h5 || vti || phase) {
    const grid::NodeFields& f = coupler_->sample_grid(sim_);
    if (phase) {
      const double ta = now_s();
      phase_->add(t, f.at("u").values.data(), f.at("w").values.data(), f.at("vorticity").values.data());
      ++progress_.phase_samples;
      accumulate_wall_s_ += now_s() - ta;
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
        viz::write_grid_vti(dir_ / "grid" / name, f, t);
        grid_pvd_->add(t, std::string("grid/") + name);
      }
      progress_.grid_pvd_t.push_back(t);
      ++progress_.vti_index;
      next_vti_ = progress_.vti_index * cc.grid.vti_interval;
    }
    wall_s_ += now_s() - t0;
  }
  flush_series(final);
}

// Why not flush more often: in SWMR mode HDF5 never reuses freed file space, so each flush
// leaks the partly filled chunks it writes, and the files would grow many times over their data.
void RunOutputs::flush_series(bool force) {
  const double now = now_s();
  if (!force && now - last_flush_wall_ < flush_gap_s_) return;
  if (!force) flush_gap_s_ = std::min(2.0 * flush_gap_s_, 300.0);
  const double t0 = now;
  if (gauge_rec_) gauge_rec_->flush();
  if (grid_rec_) grid_rec_->flush();
  last_flush_wall_ = now_s();
  wall_s_ += last_flush_wall_ - t0;
}

void RunOutputs::close() {
  if (gauge_rec_) gauge_rec_->close();
  if (grid_rec_) grid_rec_->close();
}

// turbulence.pvd over one period (one .vti per phase bin, at the bin's phase time) and
// turbulence/mean.vti (period means), from the online sums so far.
void RunOutputs::write_turbulence_fields() {
  const cases::TurbulenceConfig& tc = cfg_.turbulence;
  analysis::EnsembleOptions opt;
  opt.blocks_per_period = tc.bins;
  opt.transverse_factor = tc.transverse_factor;
  opt.rho = cfg_.solver.rho0;
  const grid::GridSpec& spec = coupler_->grid_spec();
  const std::filesystem::path dir = dir_ / "turbulence";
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
  viz::PvdCollection pvd(dir_ / "turbulence.pvd");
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

void RunOutputs::write_summary(const RunResult& r, const PaddleAbsorption* absorption) const {
  nlohmann::json j;
  j["case"] = cfg_.name;
  j["status"] = r.status;
  j["case_file"] = std::filesystem::absolute(cfg_.file).string();
  j["scheme"] = sim_.scheme().description();
  j["integrator"] = sph::integrator_name(cfg_.solver.integrator);
  j["t_end_s"] = sim_.time();
  j["wall_time_s"] = r.wall_s;
  j["segments"] = r.segments;
  if (!r.checkpoint.empty()) j["checkpoint_file"] = "checkpoint.h5";
  j["steps"] = r.steps;
  j["settle"] = {{"simulated_s", cfg_.settle}, {"steps", r.settle_steps}};
  j["force_evaluations_per_step"] = r.steps > 0 ? double(r.force_evaluations) / double(r.steps) : 0.0;
  j["force_limited_fraction"] = sim_.force_limited_fraction();  // steps bound by sqrt(h/|a|), not by sound and viscosity
  j["particles"] = {{"fluid", r.fluid}, {"walls", r.walls}, {"total", r.particles}};
  j["particle_steps_per_s"] = r.particle_steps_per_s();
  j["force_evaluations_per_s"] = r.force_evaluations_per_s();
  j["threads"] = r.threads;
  {
    const EstimateComparison ec = compare_with_estimate(cfg_, r, sim_.time());
    j["estimate"] = {{"assumes", kEstimateAssumes}, {"steps", ec.steps}, {"wall_s", ec.wall_s}, {"force_evaluations_per_s", ec.rate},
                     {"steps_ratio", ec.steps_ratio}, {"rate_ratio", ec.rate_ratio}, {"wall_ratio", ec.wall_ratio}};
  }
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
  j["fluid_put_back_from_walls"] = sim_.put_back_from_walls();  // corrections by boundary.keep_fluid_out (this process)
  j["isolated_fluid_set_to_rest"] = sim_.isolated_set_to_rest();  // by boundary.isolated_at_rest (this process)
  j["max_speed_end_m_per_s"] = r.end.u_max;
  if (!r.front.t.empty()) j["front_file"] = "front.csv";
  if (cfg_.breaking.enabled) j["breaking_file"] = "breaking.csv";
  if (!cfg_.probes.probes.empty()) j["pressure_file"] = "pressure.csv";
  if (absorption) {
    const sph::Paddle::State& st = sim_.paddle()->state();
    j["absorption"] = {{"file", "absorption.csv"}, {"updates", st.updates}, {"clamped_updates", st.clamped_updates},
                       {"max_abs_offset_m", st.max_abs_offset}, {"max_offset_m", cfg_.wavemaker.absorption_max_offset},
                       {"wall_s_this_segment", absorption->wall_s()}};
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
  viz::write_atomically(dir_ / "summary.json", j.dump(2) + "\n");
}

}  // namespace surfsph::app
