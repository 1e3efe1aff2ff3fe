#pragma once
// Monaghan (1992) artificial viscosity: du_a/dt += -Σ_b m_b Π_ab ∇_a W_ab with
// Π_ab = -alpha c̄_ab μ_ab / rhō_ab for approaching pairs (u_ab·r_ab < 0), zero otherwise,
// μ_ab = h u_ab·r_ab / (r_ab^2 + 0.01 h^2). Monaghan, Annu. Rev. Astron. Astrophys. 30 (1992).
#include "sph/pair.hpp"

namespace surfsph::sph {

struct ArtificialViscosityMonaghan1992 {
  static constexpr bool active = true;
  double alpha, h;
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    // branch-free: receding pairs (u_ab·r_ab >= 0) get mu = 0, so Π = 0
    const double mu = h * std::min(q.u_dot_r(), 0.0) * q.inv_r2e;
    const double pi_ab = -alpha * 0.5 * (s.cs + P.cs[q.b]) * mu / (0.5 * (s.rho + P.rho[q.b]));
    const double f = -P.m[q.b] * pi_ab * q.F;
    acc.ax += f * q.rx;
    acc.az += f * q.rz;
  }
};

}  // namespace surfsph::sph
