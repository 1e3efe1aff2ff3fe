#include "sph/simulation.hpp"

#include <cmath>
#include <utility>

namespace surfsph::sph {

namespace {
// The cell list's skin beyond the support, in units of h: a step's predictor moves a particle
// 0.5 dt |u| <= 0.5 CFL h |u| / c, about 0.015 h at CFL 0.3 and |u| = 0.1 c, so one list (and
// one sort) serves both stages of a step; a faster particle makes the step sort again.
// Cells of half (support + skin), searched 5 x 5: 10 % more candidates than without a skin.
constexpr double skin_over_h = 0.1;
}  // namespace

Simulation::Simulation(const SolverConfig& cfg, Particles particles, const grid::Box& box)
    : cfg_(cfg), P_(std::move(particles)), box_(box), scheme_(make_scheme(cfg)),
      cells_(box, 0.5 * (scheme_->support() + skin_over_h * cfg.h), 2), integrator_(make_integrator(cfg)),
      eos_(cfg.rho0, cfg.c0, cfg.gamma) {
  P_.shrink_to_fit();  // arrays built by push_back (a scene, a checkpoint) carry up to 2x spare capacity
  sort_by_cell(P_, cells_, skip_, order_);
}

const StepReport& Simulation::step() {
  report_ = StepReport{};
  last_dt_ = integrator_->step(P_, cells_, *scheme_, time_, steps_, paddle_ ? &*paddle_ : nullptr);
  time_ += last_dt_;
  ++steps_;
  if (cfg_.keep_fluid_out) put_back_ += scheme_->keep_fluid_out_of_walls(P_, cells_);
  if (cfg_.isolated_at_rest) rested_ += scheme_->rest_isolated_fluid(P_);
  cells_current_ = false;
  if (cfg_.density == DensityTreatment::shepard && steps_ % cfg_.shepard_period == 0)
    scheme_->shepard_filter(P_, current_cells());
  if (cfg_.shifting == ShiftingType::sun2017) {
    scheme_->shift_particles(P_, current_cells(), cfg_.cfl * cfg_.shifting_mach * 4.0 * cfg_.h * cfg_.h);
    cells_current_ = false;
  }
  check_particles();
  return report_;
}

void Simulation::rollback() {
  const Integrator::State& s = integrator_->state_before();
  if (s.x.size() != P_.size()) return;  // no step taken yet
  P_.x = s.x; P_.z = s.z; P_.u = s.u; P_.w = s.w; P_.rho = s.rho;
  // the lagged fields came from the failed step: recomputed from the restored state when needed
  for (auto* a : lagged(P_)) a->clear();
  Integrator::forget_history(P_);
  for (const LostParticle& l : report_.lost)
    for (std::size_t a = 0; a < P_.size(); ++a)
      if (P_.id[a] == l.id) P_.kind[a] = Kind::fluid;
  report_.lost.clear();
  time_ -= last_dt_;
  --steps_;
  cells_current_ = false;
}

void Simulation::restore(Particles particles, double time, std::int64_t steps, double last_dt) {
  P_ = std::move(particles);
  P_.shrink_to_fit();
  time_ = time;
  steps_ = steps;
  last_dt_ = last_dt;
  cells_current_ = false;
}

void Simulation::damp_velocities(double factor) {
  for (std::size_t a = 0; a < P_.size(); ++a)
    if (P_.kind[a] == Kind::fluid) { P_.u[a] *= factor; P_.w[a] *= factor; }
  integrator_->scale_carried_velocities(P_, factor);
}

// Every particle, fluid or wall: a non-finite field is a blow-up (reported, left as is for
// rollback()); a finite fluid particle outside the box is lost (marked, frozen, reported).
void Simulation::check_particles() {
  const int n = static_cast<int>(P_.size());
  // the field that is not finite, else "" for a fluid particle outside the box, else nullptr
  auto problem = [&](int a) -> const char* {
    if (P_.kind[a] == Kind::lost) return nullptr;
    const double x = P_.x[a], z = P_.z[a];
    if (const char* field = !std::isfinite(x) ? "x" : !std::isfinite(z) ? "z" : !std::isfinite(P_.u[a]) ? "u"
                          : !std::isfinite(P_.w[a]) ? "w" : !std::isfinite(P_.rho[a]) ? "rho" : nullptr)
      return field;
    const bool outside = x < box_.x_min || x > box_.x_max || z < box_.z_min || z > box_.z_max;
    return P_.kind[a] == Kind::fluid && outside ? "" : nullptr;
  };
  // a parallel scan first: almost every step has nothing to report, and a serial pass over
  // all particles left the second thread waiting
  int flagged = 0;
#pragma omp parallel for schedule(static) reduction(max : flagged)
  for (int a = 0; a < n; ++a)
    if (problem(a)) flagged = 1;
  if (!flagged) return;
  const Integrator::State& before = integrator_->state_before();
  for (int a = 0; a < n; ++a) {
    const char* field = problem(a);
    if (!field) continue;
    if (*field) {
      if (report_.nonfinite++ == 0) {
        report_.bad_id = P_.id[a];
        report_.bad_kind = P_.kind[a];
        report_.bad_field = field;
        const std::size_t i = static_cast<std::size_t>(a);
        report_.bad_x = i < before.x.size() ? before.x[i] : P_.x[a];
        report_.bad_z = i < before.z.size() ? before.z[i] : P_.z[a];
      }
      continue;
    }
    report_.lost.push_back({P_.id[a], time_, P_.x[a], P_.z[a], P_.u[a], P_.w[a]});
    P_.kind[a] = Kind::lost;
    P_.u[a] = P_.w[a] = 0.0;
    cells_current_ = false;
  }
}

const grid::CellList& Simulation::current_cells() {
  if (!cells_current_) {
    index_particles(P_, cells_, skip_);
    cells_current_ = true;
  }
  return cells_;
}

void Simulation::vorticity(std::vector<double>& omega) { scheme_->vorticity(P_, current_cells(), omega); }

namespace {
// Neumaier's compensated sum: the total does not depend on the (re-sorted) particle order
// beyond the last bit, so a fixed mass reads as fixed.
struct CompensatedSum {
  double s = 0, c = 0;
  void add(double v) {
    const double t = s + v;
    c += std::abs(s) >= std::abs(v) ? (s - t) + v : (v - t) + s;
    s = t;
  }
  double value() const { return s + c; }
};
}  // namespace

Diagnostics Simulation::diagnostics(double z_ref) {
  Diagnostics d;
  CompensatedSum mass;
  for (std::size_t a = 0; a < P_.size(); ++a) {
    const Kind k = P_.kind[a];
    if (k == Kind::lost) { ++d.lost; mass.add(P_.m[a]); continue; }
    if (k == Kind::wall) {
      if (scheme_->wall_density_evolves()) d.internal += P_.m[a] * eos_.internal_energy(P_.rho[a]);
      continue;
    }
    const double m = P_.m[a], u = P_.u[a], w = P_.w[a];
    ++d.fluid;
    mass.add(m);
    d.kinetic += 0.5 * m * (u * u + w * w);
    d.potential += m * cfg_.g * (P_.z[a] - z_ref);
    d.internal += m * eos_.internal_energy(P_.rho[a]);
    d.px += m * u;
    d.pz += m * w;
    d.u_max = std::max(d.u_max, std::sqrt(u * u + w * w));
  }
  d.mass = mass.value();
  if (scheme_->walls_store_energy()) d.internal += scheme_->wall_energy(P_, current_cells());
  return d;
}

}  // namespace surfsph::sph
