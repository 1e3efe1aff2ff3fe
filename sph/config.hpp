#pragma once
// The solver's configuration, resolved once per run from the case file. The scheme
// factory turns the enum choices into one compile-time specialised pair loop.
#include <string>

namespace surfsph::sph {

enum class KernelType { cubic, wendland };
enum class ViscosityType { artificial, laminar, laminar_sps };
enum class DensityTreatment { none, shepard, molteni2009, fourtakas2019, antuono2010 };
enum class WallType { dynamic, repulsive, mdbc };
enum class ShiftingType { none, sun2017 };
enum class IntegratorType { symplectic, leapfrog, verlet };
// force evaluations per step (sph/integrator.hpp)
inline int evaluations_per_step(IntegratorType i) { return i == IntegratorType::symplectic ? 2 : 1; }
inline const char* integrator_name(IntegratorType i) {
  return i == IntegratorType::leapfrog ? "leapfrog" : i == IntegratorType::verlet ? "verlet" : "symplectic";
}
// dynamic and mdbc walls share the layout: layers of fluid-like particles outside the fluid
inline bool wall_layers_like_fluid(WallType w) { return w != WallType::repulsive; }

struct SolverConfig {
  KernelType kernel = KernelType::wendland;
  ViscosityType viscosity = ViscosityType::artificial;
  DensityTreatment density = DensityTreatment::none;
  WallType wall = WallType::dynamic;
  double dx = 0.01;
  double h = 0.013;
  double rho0 = 1000, c0 = 20, gamma = 7, g = 9.81;
  double alpha = 0.02;       // artificial viscosity
  double nu = 1e-6;          // laminar viscosity, m^2/s
  double sps_cs = 0.12, sps_ci = 0.0066;  // SPS Smagorinsky and isotropic constants (Dl = dx)
  double delta = 0.1;        // density diffusion coefficient
  bool renormalise_where_cut = false;  // Fourtakas diffusion: δ-SPH's renormalised gradient where the support is cut
  int shepard_period = 30;   // steps between Shepard filters
  double xsph_eps = 0.0;     // 0 = off
  ShiftingType shifting = ShiftingType::none;  // particle shifting once per step (shifting_sun2017.hpp)
  double shifting_mach = 0.1;  // Ma in its coefficient CFL · Ma · (2h)²
  bool keep_fluid_out = false;  // mDBC: fluid found behind the wall surface put back on it (wall_containment.hpp)
  bool isolated_at_rest = false;  // mDBC: a fluid particle with no fluid neighbour takes rho0 after each step
  double wall_spacing = 0.005;  // Δb of repulsive walls
  int repulsive_power = 0;      // their resting profile: 0 Monaghan & Kos's R̂, n the inverse power q^-n - 1
  double depth = 0.3;           // reference depth d0 (the c0 depth): the still water repulsive walls hold
  double still_level = 0.3;     // z of the still water's surface (the fluid blocks' top): δ-SPH's hydrostatic column
  double cfl = 0.2;
  IntegratorType integrator = IntegratorType::symplectic;
  int verlet_euler_steps = 10;  // Verlet: every this many steps an Euler step damps its parasitic mode
  double fixed_dt = 0.0;     // > 0: fixed step
};

}  // namespace surfsph::sph
