#pragma once
// Density diffusion, "delta-SPH" (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180):
// drho_a/dt += 2 δ h c0 Σ_b (rho_b - rho_a) (r_ba·∇_a W_ab) / (r_ab^2 + eta^2) V_b,
// V_b = m_b / rho_b. Fluid-fluid pairs only. Note: in still water it diffuses the
// hydrostatic density gradient too; Fourtakas et al. (2019) corrects that.
#include "sph/pair.hpp"

namespace surfsph::sph {

struct DensityDiffusionMolteni2009 {
  static constexpr bool active = true;
  double coef;  // 2 δ h c0
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    // r_ba·∇_a W = -r^2 F
    acc.drho -= coef * (P.rho[q.b] - s.rho) * q.r2 * q.F * q.inv_r2e * P.vol[q.b];
  }
};

}  // namespace surfsph::sph
