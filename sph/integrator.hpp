#pragma once
// A time integrator owns the stages of a step: when the scheme is evaluated and how the
// rates advance the particles. Chosen once per run (time.integrator); the pair loop is the
// scheme's, so a virtual call per step costs nothing measurable.
#include <cstdint>
#include <memory>
#include <vector>

#include "grid/cell_list.hpp"
#include "sph/config.hpp"
#include "sph/particles.hpp"
#include "sph/paddle_absorption_schaffer2000.hpp"
#include "sph/scheme.hpp"

namespace surfsph::sph {

class Integrator {
 public:
  explicit Integrator(const SolverConfig& cfg) : cfg_(cfg) {}
  virtual ~Integrator() = default;
  // Advances P by one step from time t (`step_index`: steps taken since the clock started).
  // The particles are sorted by cell at the start of the step; `cells` reaches a skin
  // beyond the scheme's support (reach_radius() - support()). Moving boundary particles
  // follow `paddle` (if given) exactly at each stage's time. Returns the step taken.
  virtual double step(Particles& P, grid::CellList& cells, Scheme& scheme, double t, std::int64_t step_index,
                      const Paddle* paddle) = 0;
  // Drops what the integrator carries from step to step in P (after a rollback).
  static void forget_history(Particles& P) { P.carried.clear(); P.carried_dt = 0; }
  // Fluid velocities were scaled by `factor` (settling): the same for velocities it carries.
  virtual void scale_carried_velocities(Particles&, double) const {}

  const Rates& last_rates() const { return rates_; }
  // The particle fields at the start of the last step (what a rollback restores).
  struct State {
    std::vector<double> x, z, u, w, rho;
  };
  const State& state_before() const { return s0_; }
  // Steps that re-sorted the particles between two stages (a particle outran the skin).
  std::int64_t mid_step_sorts() const { return mid_step_sorts_; }
  // Evaluations whose step was bound by the force criterion sqrt(h/|a|) rather than the
  // sound-and-viscosity one (where the step goes at fine resolution).
  std::int64_t force_limited_evaluations() const { return force_limited_; }
  std::int64_t evaluations() const { return evaluations_; }  // by this integrator (not restored ones)

 protected:
  // Sorts, sets the walls and evaluates the scheme at P's state; returns the step size the
  // rates allow: CFL min(min_a sqrt(h/|a_a|), min_a h/(c_a + max_b |mu_ab|)) (SPEC §2), or the fixed step.
  // When it re-orders P, order_ holds the permutation (new i = old order_[i]) and
  // resorted_ is set, for arrays the integrator keeps beside the particles.
  double evaluate(Particles& P, grid::CellList& cells, Scheme& scheme);
  // Whether P carries `arrays` arrays of its size from the previous step.
  static bool carries(const Particles& P, std::size_t arrays);
  // Walls whose density follows continuity (dynamic ones) never drop below rho0, so they
  // never pull fluid in (boundary_dynamic_crespo2007.hpp).
  double wall_rho(double rho) const { return rho < cfg_.rho0 ? cfg_.rho0 : rho; }

  SolverConfig cfg_;
  Rates rates_;
  State s0_;
  std::vector<std::uint8_t> skip_;
  std::vector<int> order_;
  bool resorted_ = false;
  std::vector<double> scratch_;
  std::int64_t mid_step_sorts_ = 0;
  std::int64_t force_limited_ = 0, evaluations_ = 0;
};

std::unique_ptr<Integrator> make_integrator(const SolverConfig& cfg);

}  // namespace surfsph::sph
