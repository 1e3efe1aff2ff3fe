#pragma once
// What every pair term sees: read-only particle arrays, particle a's values read once, the
// pair geometry, and the accumulator of a's rates. Terms are gather-style: each particle
// sums over its own neighbours, so results do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sph/particles.hpp"

namespace surfsph::sph {

struct ParticleView {
  const double *x, *z, *u, *w, *rho, *m, *nx, *nz;
  const double *p, *prho2, *cs;  // pressure, P/rho^2, sound speed: derived once per evaluation
  const double *vol, *inv_rho;   // m/rho and 1/rho: derived once per evaluation (no division per pair)
  const double* fluid;           // 1 for a fluid particle, 0 otherwise: a factor, not a branch, in SIMD loops
  const Kind* kind;
  const double *tau_xx = nullptr, *tau_xz = nullptr, *tau_zz = nullptr;  // SPS stress / rho of the previous evaluation (SPS only)
  const double *grho_x = nullptr, *grho_z = nullptr;  // renormalised density gradient (δ-SPH diffusion only)
  const double* rho_star = nullptr;                    // rho minus the still water's column (δ-SPH diffusion only)
};

// The sums of one particle's renormalised density gradient (δ-SPH diffusion): the matrix
// Σ_b (r_b - r_a) ⊗ ∇_a W_ab V_b (symmetric: xx, xz, zz) and Σ_b (rho*_b - rho*_a) ∇_a W_ab V_b.
struct DensityGradientSums {
  double mxx = 0, mxz = 0, mzz = 0, gx = 0, gz = 0;
  DensityGradientSums& operator+=(const DensityGradientSums& o) {
    mxx += o.mxx; mxz += o.mxz; mzz += o.mzz; gx += o.gx; gz += o.gz;
    return *this;
  }
};

struct Self {  // particle a
  int a;
  double x, z, u, w, rho, p, prho2, cs, inv_rho;
};

struct Pair {  // r_ab = r_a - r_b, u_ab = u_a - u_b, grad_a W_ab = (rx, rz) * F
  std::int64_t b;  // 64-bit: the same width as the doubles, so SIMD loops keep one register per double
  double rx, rz, r2, r, F, ux, uz;
  double inv_r2e;  // 1 / (r^2 + eta^2), eta^2 = 0.01 h^2: every 1/r^2 term shares this one division
  double u_dot_r() const { return ux * rx + uz * rz; }
};

struct Acc {
  double ax = 0, az = 0, drho = 0, xu = 0, xw = 0;
  double mu_max = 0;  // max_b |h u_ab.r_ab / (r^2 + eta^2)|, for the time step
  double walls = 0;   // neighbours within the support that are not fluid (mDBC's fluid: for keep_fluid_out_of_walls)
  double fluids = 0;  // fluid neighbours within the support (mDBC: for rest_isolated_fluid)
};

// A policy that adds nothing; `active` lets the scheme skip work at compile time.
struct NoTerm {
  static constexpr bool active = false;
  template <class... T> void operator()(T&&...) const {}
};

}  // namespace surfsph::sph
