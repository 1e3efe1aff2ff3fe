#pragma once
// Kick-drift-kick leapfrog (velocity Verlet) with the density kicked alongside the velocity,
// one force evaluation per step: the rates a^n, ρ̇^n, x̂^n come from the previous step's
// evaluation and are carried to this one (Particles::carried), so
//   kick   u^½ = u^n + Δt/2 a^n,  rho^½ = rho^n + Δt/2 ρ̇^n
//   drift  r^{n+1} = r^n + Δt (u^½ + x̂^n)
//   evaluate a^{n+1}, ρ̇^{n+1}, x̂^{n+1} at r^{n+1} with the predicted u^½ + Δt/2 a^n, rho^½ + Δt/2 ρ̇^n
//   kick   u^{n+1} = u^½ + Δt/2 a^{n+1},  rho^{n+1} = rho^½ + Δt/2 ρ̇^{n+1},
// the step Δt being the one the carried rates allow (SPEC §2's formula). The positions
// follow velocity Verlet, symplectic for forces of position alone; the velocity-dependent
// terms (viscosity, diffusion, continuity) see the predicted state, which is second order
// (for the acoustic pair rho-u the scheme is the midpoint rule's Taylor twin, as stable as
// the predictor-corrector's). The first step, and the first after a rollback, evaluate at
// the start as well. Shifting and the Shepard filter act after a step's evaluation: the next
// step's first kick then uses rates of the state before them.
#include "sph/integrator.hpp"

namespace surfsph::sph {

class LeapfrogIntegrator : public Integrator {
 public:
  using Integrator::Integrator;
  double step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t step_index,
              const Paddle* paddle) override;

 private:
  void carry(Particles& P, double dt);
  std::vector<double> u_half_, w_half_, rho_half_;
};

}  // namespace surfsph::sph
