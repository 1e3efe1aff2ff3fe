#pragma once
// Density diffusion with the hydrostatic part removed (Fourtakas, Dominguez, Vacondio &
// Rogers 2019, Comput. Fluids 190): as Molteni & Colagrossi (2009) but diffusing
// rho_ba^T - rho_ba^H, with rho_ba^H = rho0 [(1 + rho0 g (z_a - z_b)/B)^(1/γ) - 1], so
// that a fluid at rest in hydrostatic balance feels no diffusion. Fluid-fluid pairs only.
#include "sph/pair.hpp"

namespace surfsph::sph {

struct DensityDiffusionFourtakas2019 {
  static constexpr bool active = true;
  double coef;  // 2 δ h c0
  double rho0, g_over_c0sq_gamma;  // rho0 g / B = gamma g / c0^2
  double inv_gamma;
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    // (1 + e)^(1/γ) - 1 to second order in e: e = rho0 g Δz / B is below 0.01 across a kernel at
    // c0 = 10 sqrt(g d), so the neglected e^3 term is about 1e-5 of the result: no pow() per pair.
    const double e = g_over_c0sq_gamma * q.rz;  // q.rz = z_a - z_b
    const double rho_h = rho0 * inv_gamma * e * (1.0 + 0.5 * (inv_gamma - 1.0) * e);
    const double drho = (P.rho[q.b] - s.rho) - rho_h;
    acc.drho -= coef * drho * q.r2 * q.F * q.inv_r2e * P.vol[q.b];
  }
};

}  // namespace surfsph::sph
