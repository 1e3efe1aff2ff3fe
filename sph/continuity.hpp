#pragma once
// Continuity equation (Monaghan 1992; SPEC §2): drho_a/dt = Σ_b m_b u_ab · ∇_a W_ab.
#include "sph/pair.hpp"

namespace surfsph::sph {

struct Continuity {
  void operator()(const ParticleView& P, const Self&, const Pair& q, Acc& acc) const {
    acc.drho += P.m[q.b] * q.F * q.u_dot_r();
  }
};

}  // namespace surfsph::sph
