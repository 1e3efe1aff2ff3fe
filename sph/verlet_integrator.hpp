#pragma once
// Verlet time stepping as in DualSPHysics (Crespo et al. 2015),
// one force evaluation per step, the rates a^n, ρ̇^n taken at step n's state:
//   u^{n+1} = u^{n-1} + 2Δt a^n,  r^{n+1} = r^n + Δt (u^n + x̂^n) + Δt²/2 a^n,
//   rho^{n+1} = rho^{n-1} + 2Δt ρ̇^n,
// and every time.verlet_euler_steps steps (and whenever step n-1 is not known: the first
// step, after a rollback) an Euler step u^{n+1} = u^n + Δt a^n, rho^{n+1} = rho^n + Δt ρ̇^n
// that keeps the two leapfrog sequences (even and odd steps) from drifting apart. The
// state n-1 travels with the particles (Particles::carried: u, w, rho), so a
// restarted run continues bit for bit.
#include "sph/integrator.hpp"

namespace surfsph::sph {

class VerletIntegrator : public Integrator {
 public:
  using Integrator::Integrator;
  double step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t step_index,
              const Paddle* paddle) override;
  void scale_carried_velocities(Particles& P, double factor) const override;
};

}  // namespace surfsph::sph
