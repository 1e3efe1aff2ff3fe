#pragma once
// Symplectic position-Verlet predictor-corrector (Leimkuhler et al. 1996, as in
// DualSPHysics), two force evaluations per step:
//   predictor  r^½ = r^n + Δt/2 (u^n + x̂^n), u^½ = u^n + Δt/2 a^n, rho^½ = rho^n + Δt/2 ρ̇^n
//   corrector  u^{n+1} = u^n + Δt a^½, r^{n+1} = r^n + Δt (u^n + u^{n+1})/2 + Δt x̂^½,
//              rho^{n+1} = rho^n (2 - ε)/(2 + ε), ε = -(ρ̇/rho)^½ Δt,
// with the step taken from the predictor's rates. One cell list serves both stages: only
// when a particle moves more than half the skin in the predictor are they sorted again.
#include "sph/integrator.hpp"

namespace surfsph::sph {

class SymplecticIntegrator : public Integrator {
 public:
  using Integrator::Integrator;
  double step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t step_index,
              const Paddle* paddle) override;
};

}  // namespace surfsph::sph
