#pragma once
// sph/: weakly compressible SPH (SPEC §2).
//
// A scheme composes the pair terms (one file each) into the force evaluation. The set of
// terms is chosen once per run by make_scheme(), which instantiates WcsphScheme for that
// combination: the pair loop holds no run-time feature switches.
#include <memory>

#include "grid/cell_list.hpp"
#include "sph/config.hpp"
#include "sph/eos_tait.hpp"
#include "sph/particles.hpp"

namespace surfsph::sph {

class Scheme {
 public:
  virtual ~Scheme() = default;
  // Rates of every particle at the current state; `cells` must be built on P's positions.
  virtual void evaluate(const Particles& P, const grid::CellList& cells, Rates& R) = 0;
  // Sets the wall particles' state from the fluid's before an evaluation, where the boundary
  // treatment asks for it (mDBC: their density from their ghost nodes); a no-op otherwise.
  virtual void prepare_walls(Particles& P, const grid::CellList& cells) = 0;
  // Shepard density filter: rho_a <- Σ_b m_b W_ab / Σ_b V_b W_ab (fluid particles).
  virtual void shepard_filter(Particles& P, const grid::CellList& cells) = 0;
  // Particle shifting (shifting_sun2017.hpp): moves the fluid particles by δr_a, with
  // coefficient = CFL · Ma · (2h)² (m²); `cells` must be built on P's positions.
  virtual void shift_particles(Particles& P, const grid::CellList& cells, double coefficient) = 0;
  // Particle vorticity ω_a = Σ_b V_b [w_ab ∂W/∂x_a - u_ab ∂W/∂z_a] (SPEC §2) over fluid
  // neighbours, with the kernel-gradient correction (vorticity_bonet_lok1999.hpp).
  virtual void vorticity(const Particles& P, const grid::CellList& cells, std::vector<double>& omega) = 0;
  // Puts fluid particles found behind a wall's surface back on it (wall_containment.hpp), where
  // the boundary treatment has such a surface (mDBC); returns how many it moved. `cells` must
  // be in P's order (built at the last evaluation, the particles moved within its skin since).
  virtual int keep_fluid_out_of_walls(Particles&, const grid::CellList&) { return 0; }
  // Gives every fluid particle that had no other fluid particle within its support at the last
  // evaluation the rest density, where the boundary treatment asks for it (mDBC); returns how
  // many. Such a particle is a drop at the ambient pressure: its continuity-integrated density
  // measures only its approach to the walls, whose mDBC density is its own (it is their ghost
  // nodes' only fluid), so on a dry bed it bounces on a density spring that gains energy.
  virtual int rest_isolated_fluid(Particles&) { return 0; }
  virtual double support() const = 0;
  // Whether wall particles' densities follow continuity (dynamic walls); otherwise the
  // integrator leaves them as they are (repulsive: rho0; mDBC: set by prepare_walls).
  virtual bool wall_density_evolves() const = 0;
  // Whether the walls store energy of their own (repulsive walls: the potential of their
  // resting push), and that energy, J/m: Σ over fluid-wall pairs within reach (0 otherwise).
  virtual bool walls_store_energy() const { return false; }
  virtual double wall_energy(const Particles&, const grid::CellList&) const { return 0.0; }
  // The SPS eddy viscosity nu_t of each particle at the last force evaluation (m^2/s), or
  // nullptr when the scheme has no SPS closure.
  virtual const std::vector<double>* eddy_viscosity() const { return nullptr; }
  virtual const char* description() const = 0;
};

std::unique_ptr<Scheme> make_scheme(const SolverConfig& cfg);

}  // namespace surfsph::sph
