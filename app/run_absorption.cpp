#include "app/run_absorption.hpp"

#include <algorithm>
#include <cmath>

#include "coupling/gauges.hpp"
#include "grid/wall_clock.hpp"

namespace surfsph::app {

namespace {
const char* kAbsorptionHeader = "t_s,paddle_x_m,offset_m,u_corr_m_per_s,eta_measured_m,eta_target_m,error_filtered_m,error_mean_m";
}  // namespace

PaddleAbsorption::PaddleAbsorption(const cases::CaseConfig& cfg, sph::Simulation& sim, const std::vector<double>& state)
    : cfg_(cfg),
      sim_(sim),
      target_(cases::target_wave(cfg.wavemaker, cfg.solver.g)),
      projector_(cfg.solver.kernel, cfg.solver.h, cfg.coupling.complete_kernel_sum, cfg.coupling.interior) {
  const cases::WavemakerConfig& w = cfg_.wavemaker;
  const sph::AbsorptionParams a{w.depth, cfg_.solver.g, w.absorption_filter_time, w.absorption_drift_time, w.absorption_max_offset,
                                std::max(1, int(std::lround(w.period / w.absorption_interval)))};
  sph::Paddle paddle(cases::paddle_motion(w, cfg_.solver.g), a);
  if (!state.empty()) paddle.restore(state);
  sim_.set_paddle(paddle);
  next_ = double(paddle.state().updates + 1) * w.absorption_interval;
}

void PaddleAbsorption::open_log(const std::filesystem::path& dir) { log_ = CsvLog(dir / "absorption.csv", kAbsorptionHeader); }

void PaddleAbsorption::resume_log(const std::filesystem::path& dir) {
  log_ = CsvLog::resume(dir / "absorption.csv", kAbsorptionHeader, std::size_t(sim_.paddle()->state().updates + 1));
}

void PaddleAbsorption::read(bool calibrate) {
  const double t0 = now_s();
  sph::Paddle& p = *sim_.paddle();
  const cases::WavemakerConfig& w = cfg_.wavemaker;
  const double t = sim_.time(), x = p.position(t) + w.absorption_gauge;
  const double level = coupling::surface_level_at(projector_, coupling::particle_source(sim_.particles(), sim_.current_cells()),
                                                  x, cfg_.geometry.bed_z(x), cfg_.still_water_level + w.depth, cfg_.solver.dx);
  const double target = target_.eta(w.absorption_gauge, t);
  if (calibrate) {
    p.calibrate(std::isfinite(level) ? level : cfg_.still_water_level);
  } else {
    if (std::isfinite(level)) p.update(t, level, target);  // a dry column (a blow-up) keeps the last correction
    next_ = double(p.state().updates + 1) * w.absorption_interval;
  }
  const sph::Paddle::State& st = p.state();
  log_.row("%.6f,%.7f,%.7f,%.7f,%.7f,%.7f,%.6e,%.6e", t, p.position(t), p.offset(t), st.u_corr, level - st.reference, target,
           st.filtered, st.mean);
  wall_s_ += now_s() - t0;
}

}  // namespace surfsph::app
