#pragma once
// One WCSPH simulation: particles, their cell list, the scheme and the integrator. No
// globals: several simulations can live in one process (the tests rely on it).
#include <cstdint>
#include <memory>
#include <optional>

#include "grid/cell_list.hpp"
#include "sph/config.hpp"
#include "sph/eos_tait.hpp"
#include "sph/particles.hpp"
#include "sph/scheme.hpp"
#include "sph/integrator.hpp"

namespace surfsph::sph {

struct Diagnostics {
  double mass = 0;                  // fluid mass, lost particles included
  double kinetic = 0, potential = 0, internal = 0;  // fluid; internal includes dynamic walls' EOS energy
                                                    // and repulsive walls' spring energy
  double total() const { return kinetic + potential + internal; }
  double px = 0, pz = 0;            // fluid linear momentum
  double u_max = 0;                 // largest fluid particle speed
  std::size_t fluid = 0, lost = 0;
};

// A fluid particle that left the domain in a step: marked lost, frozen, counted, never
// silently dropped.
struct LostParticle {
  std::uint32_t id;
  double t, x, z, u, w;  // where and how fast it was when it left
};

// What one step found. A non-finite value (NaN, Inf) in any particle field is a blow-up:
// the step can be undone with rollback() to keep the last good state.
struct StepReport {
  std::vector<LostParticle> lost;  // fluid particles that left the box this step
  std::size_t nonfinite = 0;       // particles with a non-finite field
  // the first of them: its stable id, kind, field, and its position before the step
  std::uint32_t bad_id = 0;
  Kind bad_kind = Kind::fluid;
  const char* bad_field = "";
  double bad_x = 0, bad_z = 0;
};

class Simulation {
 public:
  // `box`: the domain; a fluid particle that leaves it (or turns NaN) is marked lost.
  Simulation(const SolverConfig& cfg, Particles particles, const grid::Box& box);

  const StepReport& step();
  // Undoes the last step (after a blow-up): particles, clock and lost marks as before it
  // (the integrator's history is dropped: a Verlet run continues with an Euler step).
  void rollback();
  // Continuing a run: replaces the state with a checkpoint's, exactly (no re-sorting, so
  // the next steps are bit-identical to those of the run that wrote it).
  void restore(Particles particles, double time, std::int64_t steps, double last_dt);
  // The paddle's motion: particles with `moving` set follow it from the clock's t = 0.
  void set_paddle(const PistonMotion& m) { paddle_.emplace(m); }
  void set_paddle(const Paddle& p) { paddle_ = p; }
  // The paddle (null without one): an absorbing paddle is updated between steps.
  const Paddle* paddle() const { return paddle_ ? &*paddle_ : nullptr; }
  Paddle* paddle() { return paddle_ ? &*paddle_ : nullptr; }
  // Dynamic relaxation: scales every fluid velocity by `factor` (used while a case settles
  // from its lattice start into discrete equilibrium, before its clock starts).
  void damp_velocities(double factor);
  // Starts the clock again at t = 0, step 0 (after settling).
  void reset_clock() { time_ = 0; steps_ = 0; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  double last_dt() const { return last_dt_; }
  std::int64_t force_evaluations() const { return evaluations_per_step(cfg_.integrator) * steps_; }
  // Steps that re-sorted the particles between their two stages (a particle outran the skin).
  std::int64_t mid_step_sorts() const { return integrator_->mid_step_sorts(); }
  // Fluid particles put back on a wall's surface (boundary.keep_fluid_out), by this process.
  std::int64_t put_back_from_walls() const { return put_back_; }
  // Isolated fluid particles given the rest density (boundary.isolated_at_rest), by this process.
  std::int64_t isolated_set_to_rest() const { return rested_; }
  // The share of this process's evaluations whose step the force criterion bound.
  double force_limited_fraction() const {
    const auto n = integrator_->evaluations();
    return n > 0 ? double(integrator_->force_limited_evaluations()) / double(n) : 0.0;
  }

  const Particles& particles() const { return P_; }
  Particles& particles() { return P_; }
  const SolverConfig& config() const { return cfg_; }
  const Scheme& scheme() const { return *scheme_; }
  const TaitEos& eos() const { return eos_; }

  // A cell list on the current positions (for post-processing: vorticity, probes).
  const grid::CellList& current_cells();
  void vorticity(std::vector<double>& omega);

  // Energies with the potential measured from z_ref.
  // Not const: walls that store energy (repulsive) need the current cell list.
  Diagnostics diagnostics(double z_ref = 0.0);

 private:
  void check_particles();

  SolverConfig cfg_;
  Particles P_;
  grid::Box box_;
  std::unique_ptr<Scheme> scheme_;
  grid::CellList cells_;
  std::unique_ptr<Integrator> integrator_;
  std::optional<Paddle> paddle_;
  TaitEos eos_;
  double time_ = 0, last_dt_ = 0;
  std::int64_t steps_ = 0;
  std::int64_t put_back_ = 0;
  std::int64_t rested_ = 0;
  bool cells_current_ = false;
  std::vector<std::uint8_t> skip_;  // scratch, kept to avoid allocating in the step loop
  std::vector<int> order_;
  StepReport report_;
};

}  // namespace surfsph::sph
