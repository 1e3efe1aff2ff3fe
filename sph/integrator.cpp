#include "sph/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "sph/leapfrog_integrator.hpp"
#include "sph/symplectic_integrator.hpp"
#include "sph/verlet_integrator.hpp"

namespace surfsph::sph {

double Integrator::evaluate(Particles& P, grid::CellList& cells, Scheme& scheme) {
  resorted_ = sort_by_cell(P, cells, skip_, order_);
  scheme.prepare_walls(P, cells);
  scheme.evaluate(P, cells, rates_);
  adopt_lagged(P, rates_);
  if (cfg_.fixed_dt > 0.0) return cfg_.fixed_dt;
  const double dt_f = rates_.acc_max > 0 ? std::sqrt(cfg_.h / rates_.acc_max) : 1e30;
  ++evaluations_;
  force_limited_ += dt_f < rates_.dt_cv_min;
  return cfg_.cfl * std::min(dt_f, rates_.dt_cv_min);
}

bool Integrator::carries(const Particles& P, std::size_t arrays) {
  if (P.carried.size() != arrays) return false;
  for (const auto& a : P.carried)
    if (a.size() != P.size()) return false;
  return true;
}

std::unique_ptr<Integrator> make_integrator(const SolverConfig& cfg) {
  if (cfg.integrator == IntegratorType::verlet) return std::make_unique<VerletIntegrator>(cfg);
  if (cfg.integrator == IntegratorType::leapfrog) return std::make_unique<LeapfrogIntegrator>(cfg);
  return std::make_unique<SymplecticIntegrator>(cfg);
}

}  // namespace surfsph::sph
