#pragma once
// Symplectic position-Verlet predictor-corrector (Leimkuhler et al. 1996, as in
// DualSPHysics), two force evaluations per step:
//   predictor  r^½ = r^n + Δt/2 (u^n + x̂^n), u^½ = u^n + Δt/2 a^n, rho^½ = rho^n + Δt/2 ρ̇^n
//   corrector  u^{n+1} = u^n + Δt a^½, r^{n+1} = r^n + Δt (u^n + u^{n+1})/2 + Δt x̂^½,
//              rho^{n+1} = rho^n (2 - ε)/(2 + ε), ε = -(ρ̇/rho)^½ Δt,
// with the variable step Δt = CFL min(min_a √(h/|a_a|), min_a h/(c_a + max_b |μ_ab|))
// (SPEC §2) taken from the predictor's rates, or a fixed step.
#include <cstdint>
#include <vector>

#include "grid/cell_list.hpp"
#include "sph/config.hpp"
#include "sph/particles.hpp"
#include "sph/piston_wavemaker.hpp"
#include "sph/scheme.hpp"

namespace surfsph::sph {

class SymplecticIntegrator {
 public:
  explicit SymplecticIntegrator(const SolverConfig& cfg) : cfg_(cfg) {}
  // Advances P by one step from time t. The particles are sorted by cell at the start of
  // the step, and that list serves both stages: `cells` must reach a skin beyond the
  // scheme's support (reach_radius() - support()), and only when a particle moves more
  // than half of it in the predictor are they sorted again (counted in mid_step_sorts()).
  // Moving boundary particles follow `paddle` (if given) exactly at each stage's time.
  // Returns the step taken.
  double step(Particles& P, grid::CellList& cells, Scheme& scheme, double t = 0, const PistonMotion* paddle = nullptr);
  const Rates& last_rates() const { return rates_; }
  // The particle fields at the start of the last step (what a rollback restores).
  struct State {
    std::vector<double> x, z, u, w, rho;
  };
  const State& state_before() const { return s0_; }
  // Steps whose predictor moved a particle beyond the cell list's skin (re-sorted mid-step).
  std::int64_t mid_step_sorts() const { return mid_step_sorts_; }

 private:
  SolverConfig cfg_;
  Rates rates_;
  State s0_;
  std::vector<std::uint8_t> skip_;
  std::vector<int> order_;
  std::vector<double> scratch_;
  std::int64_t mid_step_sorts_ = 0;
};

}  // namespace surfsph::sph
