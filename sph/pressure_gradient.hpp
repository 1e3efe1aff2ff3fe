#pragma once
// Symmetric pressure gradient (Monaghan 1992; SPEC §2):
// du_a/dt = -Σ_b m_b (P_a/rho_a^2 + P_b/rho_b^2) ∇_a W_ab.
// Pairwise antisymmetric, so linear momentum is conserved to round-off.
#include "sph/pair.hpp"

namespace surfsph::sph {

struct PressureGradient {
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    const double f = -P.m[q.b] * (s.prho2 + P.prho2[q.b]) * q.F;
    acc.ax += f * q.rx;
    acc.az += f * q.rz;
  }
};

}  // namespace surfsph::sph
