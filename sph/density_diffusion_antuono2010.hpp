#pragma once
// Density diffusion of the δ-SPH scheme (Antuono, Colagrossi, Marrone & Molteni 2010, Comput.
// Phys. Commun. 181; Antuono, Colagrossi & Marrone 2012, Comput. Phys. Commun. 183):
//   drho_a/dt += δ h c0 Σ_b ψ_ab (r_ba·∇_a W_ab) / (r_ab^2 + eta^2) V_b,
//   ψ_ab = 2 (rho_b - rho_a) - (<∇rho>_a + <∇rho>_b)·(r_b - r_a),
// with the renormalised gradient <∇rho>_a = L_a Σ_b (rho_b - rho_a) ∇_a W_ab V_b,
// L_a = [Σ_b (r_b - r_a) ⊗ ∇_a W_ab V_b]^-1 (fluid neighbours). ψ vanishes for any linear
// density field, also where the support is cut by the free surface or a wall: there Molteni's
// and Fourtakas' terms act on the first moment of the cut kernel and move density between the
// surface rows and the interior under waves, while this one leaves a linear field alone.
// Here both are taken of rho* = rho - rho^H(z), the still water's Tait column
// rho^H(z) = rho0 (1 + rho0 g (z_s - z) / B)^(1/γ) below the still level z_s removed as a
// field, so that still water feels none (on rho itself the term would act on the column's
// curvature; Fourtakas' pair difference rho_ba^H is not the difference of a field). Fluid-fluid
// pairs only.
//
// With det_full finite it is Fourtakas' term inside and δ-SPH's where the support is cut (this
// code's combination, `sph.renormalise_where_cut`): a particle whose det(L^-1) exceeds det_full
// takes a zero gradient, so a pair of such particles gets ψ_ab/2 = ρ*_b - ρ*_a, Fourtakas' term
// with the column as a field, which damps the interior's particle noise more than δ-SPH's
// (whose renormalised gradients carry part of the noise). docs/validation/wavemaker.md has
// what each does to the flume.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/pair.hpp"

namespace surfsph::sph {

struct DensityDiffusionAntuono2010 {
  static constexpr bool active = true;
  static constexpr bool needs_density_gradient = true;
  double coef;                     // 2 δ h c0 (ψ/2 below)
  double rho0, g_over_c0sq_gamma;  // rho0 g / B = gamma g / c0^2
  double inv_gamma;
  double still_level;              // z_s
  double det_full = std::numeric_limits<double>::infinity();  // above it, a zero gradient (see above)
  // det_full of the combination: a full support has about 1 (0.87-1.12 with the particles
  // jittered by 0.2 dx), a row under a flat free surface 0.25
  static constexpr double det_full_where_cut = 0.9;

  // Where det(L^-1) falls below this (about 1 with a full support, 0.25 under a flat free
  // surface, 0.06 in a right-angled corner; a particle with one or two neighbours has next to
  // none), the gradient is zero: the term then is Fourtakas' there.
  static constexpr double det_min = 0.01;

  // rho^H(z) = rho0 x^(1/γ), once per particle
  double column_base(double z) const { return std::max(0.0, 1.0 + g_over_c0sq_gamma * (still_level - z)); }
  double column(double z) const { return rho0 * std::pow(column_base(z), inv_gamma); }
  // The same for γ = 7 without std::pow, which does not vectorise: Newton's method on y^7 = x
  // from the series' first term, four steps to round-off where column7_holds (x within
  // 0.5..1.5: down to the bed wherever c0 >= 3.8 sqrt(g d), as weak compressibility needs anyway).
  static bool column7_holds(double x) { return x > 0.5 && x < 1.5; }
  double column7(double x) const {
    double y = 1.0 + (x - 1.0) * (1.0 / 7.0);
    for (int k = 0; k < 4; ++k) {
      const double y3 = y * y * y, y6 = y3 * y3;
      y -= (y6 * y - x) / (7.0 * y6);
    }
    return rho0 * y;
  }

  // One particle's renormalised gradient from its sums (DensityGradientSums); add() once per
  // fluid neighbour b, with r_ab = r_a - r_b, ∇_a W_ab = r_ab F, VF = V_b F and
  // d = rho*_b - rho*_a (inlined into the scheme's SIMD loops).
  static void add(double VF, double rx, double rz, double d, double& mxx, double& mxz, double& mzz, double& gx, double& gz) {
    // (r_b - r_a) ⊗ ∇_a W V_b = -(r_ab ⊗ r_ab) F V_b: symmetric
    mxx -= rx * rx * VF; mxz -= rx * rz * VF; mzz -= rz * rz * VF;
    gx += d * rx * VF; gz += d * rz * VF;
  }
  void gradient(const DensityGradientSums& s, double& gx, double& gz) const {
    const double det = s.mxx * s.mzz - s.mxz * s.mxz;
    if (!(det >= det_min) || det > det_full) { gx = gz = 0.0; return; }
    const double inv = 1.0 / det;
    gx = inv * (s.mzz * s.gx - s.mxz * s.gz);
    gz = inv * (s.mxx * s.gz - s.mxz * s.gx);
  }

  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    // ψ/2 = (rho*_b - rho*_a) + (<∇rho*>_a + <∇rho*>_b)·r_ab / 2
    const double psi = (P.rho_star[q.b] - P.rho_star[s.a]) +
                       0.5 * ((P.grho_x[s.a] + P.grho_x[q.b]) * q.rx + (P.grho_z[s.a] + P.grho_z[q.b]) * q.rz);
    acc.drho -= coef * psi * q.r2 * q.F * q.inv_r2e * P.vol[q.b];
  }
};

}  // namespace surfsph::sph
