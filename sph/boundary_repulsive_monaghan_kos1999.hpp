#pragma once
// Repulsive boundary particles (Monaghan & Kos 1999, J. Waterway Port Coastal Ocean Eng.
// 125(3)): one line of wall particles at spacing Δb, each pushing fluid particles along
// its normal n_b with
//   f_a = n_b R(ψ) P(ξ),  R(ψ) = A q^(-1/2) (1 - q), q = ψ / 2h < 1, A = 0.01 c_a^2 / h,
//   P(ξ) = (1 + cos(π ξ / Δb)) / 2 for |ξ| < Δb,
// ψ the normal and ξ the tangential distance from b. The P(ξ) of neighbouring wall
// particles sums to one along a straight wall, which removes the spacing ripple of the
// original Lennard-Jones-like force. Walls take no part in continuity or pressure.
//
// As in SPHysics (Gómez-Gesteira et al. 2012, Comput. Geosci. 48), the force is scaled by
// ε = ε(z) + ε(u⊥): ε(z) grows from 0.02 at the free surface to 1 at the reference depth
// d0 so that the wall pushes back about as hard as the hydrostatic pressure it replaces
// (here measured by the particle's pressure, ε(z) = 0.02 + P_a/(rho0 g d0), capped at 1,
// which also serves flows with no still-water level); ε(u⊥) = min(1, 20|u⊥|/c0) for a
// particle approaching the wall, 0 otherwise.
#include <cmath>
#include <numbers>

#include "sph/pair.hpp"

namespace surfsph::sph {

struct BoundaryRepulsiveMonaghanKos1999 {
  static constexpr const char* name = "repulsive";
  static constexpr bool wall_density_evolves = false;
  static constexpr bool walls_from_ghosts = false;
  static constexpr bool walls_in_shepard = false;
  static constexpr bool walls_have_pressure = false;
  static constexpr bool walls_as_fluid = false;  // fluid_side below, not the fluid's terms
  double h, spacing;   // Δb
  double inv_p_ref;    // 1 / (rho0 g d0)
  double inv_c0;

  template <class Viscosity>
  void fluid_side(const ParticleView& P, const Self& s, const Pair& q, Acc& acc, const Viscosity&) const {
    const double nx = P.nx[q.b], nz = P.nz[q.b];
    const double psi = q.rx * nx + q.rz * nz;
    if (psi <= 0.0) return;
    const double xi = std::abs(-q.rx * nz + q.rz * nx);
    if (xi >= spacing) return;
    const double qq = psi / (2.0 * h);
    if (qq >= 1.0) return;
    const double A = 0.01 * s.cs * s.cs / h;
    const double eps_z = std::min(1.0, 0.02 + std::max(0.0, s.p) * inv_p_ref);
    const double u_perp = s.u * nx + s.w * nz;  // walls are at rest
    const double eps_u = u_perp < 0.0 ? std::min(1.0, 20.0 * -u_perp * inv_c0) : 0.0;
    const double f = (eps_z + eps_u) * A / std::sqrt(qq) * (1.0 - qq) * 0.5 * (1.0 + std::cos(std::numbers::pi * xi / spacing));
    acc.ax += f * nx;
    acc.az += f * nz;
  }
  void wall_side(const ParticleView&, const Self&, const Pair&, Acc&) const {}
};

}  // namespace surfsph::sph
