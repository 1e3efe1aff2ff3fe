#pragma once
// Dynamic boundary particles (Crespo, Gómez-Gesteira & Dalrymple 2007, CMC 5(3)): wall
// particles that do not move but carry density (continuity with their fluid neighbours)
// and Tait pressure; the fluid sees them through the same continuity, pressure-gradient
// and viscosity terms as fluid neighbours. Their density is kept >= rho0 so that walls
// never pull fluid in (as DualSPHysics does); the integrator applies that floor.
#include "sph/continuity.hpp"

namespace surfsph::sph {

struct BoundaryDynamicCrespo2007 {
  static constexpr const char* name = "dynamic";
  static constexpr bool wall_density_evolves = true;
  static constexpr bool walls_from_ghosts = false;
  static constexpr bool walls_in_shepard = true;
  static constexpr bool walls_have_pressure = true;
  // fluid particle a, wall particle b: the fluid's own continuity, pressure-gradient and
  // viscosity terms (not density diffusion or XSPH), so the scheme's SIMD pair loop runs
  // fluid and wall neighbours alike
  static constexpr bool walls_as_fluid = true;

  // wall particle a, fluid particle b
  void wall_side(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    Continuity{}(P, s, q, acc);
  }
};

}  // namespace surfsph::sph
