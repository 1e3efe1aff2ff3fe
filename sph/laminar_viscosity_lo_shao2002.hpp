#pragma once
// Laminar viscosity (Lo & Shao 2002, Coast. Eng. J. 44; SPEC §2):
// du_a/dt += Σ_b m_b 4ν (r_ab·∇_a W_ab) / ((rho_a + rho_b)(r_ab^2 + 0.01 h^2)) u_ab.
#include "sph/pair.hpp"

namespace surfsph::sph {

struct LaminarViscosityLoShao2002 {
  static constexpr bool active = true;
  double nu;
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    const double f = P.m[q.b] * 4.0 * nu * q.r2 * q.F * q.inv_r2e / (s.rho + P.rho[q.b]);
    acc.ax += f * q.ux;
    acc.az += f * q.uz;
  }
};

}  // namespace surfsph::sph
