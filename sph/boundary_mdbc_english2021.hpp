#pragma once
// Modified dynamic boundary particles, mDBC (English, Domínguez, Vacondio, Crespo, Stansby,
// Lind, Chiapponi & Gómez-Gesteira 2021, Comp. Part. Mech. 9): the wall particles of the
// dynamic boundary (same layout, and the fluid sees them through its own continuity,
// pressure-gradient and viscosity terms), but a wall particle's density is not integrated
// by continuity: before every force evaluation it is extrapolated from the fluid around its
// ghost node g, its mirror image across the wall surface (g = r_a + (nx_a, nz_a), set by the
// scene), with a first-order consistent kernel interpolation:
//   [ Σ V_b W_gb      Σ V_b Δx W_gb      Σ V_b Δz W_gb    ] [ρ_g ]   [ Σ m_b W_gb    ]
//   [ Σ V_b Δx F_gb   Σ V_b Δx² F_gb     Σ V_b Δx Δz F_gb ] [∂xρ ] = [ Σ m_b Δx F_gb ]
//   [ Σ V_b Δz F_gb   Σ V_b Δx Δz F_gb   Σ V_b Δz² F_gb   ] [∂zρ ]   [ Σ m_b Δz F_gb ]
// over fluid particles b, Δ = r_b - r_g, V_b = m_b / rho_b, F the kernel's grad_factor (each
// row is exact for a linear density field), then rho_a = ρ_g + ∇ρ · (r_a - r_g). Where the
// matrix is near singular (|det| < 1e-3: a ghost with few fluid neighbours, at a free
// surface) the Shepard average Σ m_b W / Σ V_b W is taken instead, as in DualSPHysics; a
// ghost with no fluid neighbour gives rho0. As for dynamic walls, the density is kept
// >= rho0 so that walls never pull fluid in. The wall pressure then follows the fluid's
// own, which removes the dynamic boundary's gap of 1-1.5 dx between fluid and wall (the
// wall's density no longer has to be raised by compressing the fluid against it).
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "grid/cell_list.hpp"
#include "sph/particles.hpp"

namespace surfsph::sph {

struct BoundaryMdbcEnglish2021 {
  static constexpr const char* name = "mdbc";
  static constexpr bool wall_density_evolves = false;  // set from the ghost nodes instead
  static constexpr bool walls_from_ghosts = true;
  static constexpr bool walls_in_shepard = true;
  static constexpr bool walls_have_pressure = true;
  static constexpr bool walls_as_fluid = true;
  double rho0;

  // The near-singular limit on the matrix's determinant (dimensionless: about 1 for a ghost
  // with a full kernel support of fluid).
  static constexpr double det_min = 1e-3;

  // The extrapolated density of wall particle a from the fluid around its ghost node: the
  // ghost's candidate rows in SIMD, each rounded up to whole blocks of 4 within [0, n) (the
  // extra lanes count for nothing), the kernel sums in a fixed order. `fluid[b]` is 1 for
  // fluid particles, 0 otherwise. The particles may have moved within the list's skin since
  // `cells` was built: the ghost's rows reach support + skin.
  template <class Kernel>
  double wall_density(const Particles& P, const double* fluid, const grid::CellList& cells, const Kernel& kernel,
                      int a) const {
    const double nxa = P.nx[a], nza = P.nz[a], gx = P.x[a] + nxa, gz = P.z[a] + nza;
    const double* __restrict x = P.x.data();
    const double* __restrict z = P.z.data();
    const double* __restrict m = P.m.data();
    const double* __restrict rho = P.rho.data();
    const double r2_max = kernel.support() * kernel.support();
    const Kernel k = kernel;
    const long n = static_cast<long>(cells.indexed());
    // the matrix's rows: V W (1, Δx, Δz), V F Δx (1, Δx, Δz), V F Δz (Δz, Δz²) (A is symmetric
    // below its first row); the right-hand side m W, m F Δx, m F Δz
    double s_w = 0, s_wx = 0, s_wz = 0, s_fx = 0, s_fxx = 0, s_fxz = 0, s_fz = 0, s_fzz = 0, r_w = 0, r_fx = 0, r_fz = 0;
    const grid::CellList::Rows rows = cells.rows_of(cells.cell_of(gx, gz));
    for (int row = 0; row < rows.count; ++row) {
      const long first = rows.first[row], last = rows.last[row];
      const long count = std::min((last - first + 3) / 4 * 4, n);
      const long start = std::min(first, n - count);
#pragma omp simd reduction(+ : s_w, s_wx, s_wz, s_fx, s_fxx, s_fxz, s_fz, s_fzz, r_w, r_fx, r_fz)
      for (long b = start; b < start + count; ++b) {
        const double dx = x[b] - gx, dz = z[b] - gz, r2 = dx * dx + dz * dz;
        const bool in = (r2 < r2_max) & (b >= first) & (b < last);
        const double r = std::sqrt(r2), on = in ? fluid[b] : 0.0;
        const double mb = on * m[b], V = mb / rho[b];
        const double W = k.W(r), F = k.grad_factor(r);
        const double VW = V * W, VF = V * F, mF = mb * F;
        s_w += VW; s_wx += VW * dx; s_wz += VW * dz;
        s_fx += VF * dx; s_fxx += VF * dx * dx; s_fxz += VF * dx * dz;
        s_fz += VF * dz; s_fzz += VF * dz * dz;
        r_w += mb * W; r_fx += mF * dx; r_fz += mF * dz;
      }
    }
    Eigen::Matrix3d A;
    A << s_w, s_wx, s_wz,
         s_fx, s_fxx, s_fxz,
         s_fz, s_fxz, s_fzz;
    const Eigen::Vector3d rhs(r_w, r_fx, r_fz);
    double rho_a = rho0;
    if (std::abs(A.determinant()) >= det_min) {
      const Eigen::Vector3d s = A.partialPivLu().solve(rhs);
      rho_a = s(0) - s(1) * nxa - s(2) * nza;  // r_a - r_g = -(nx, nz)
    } else if (s_w > 0.0) {
      rho_a = r_w / s_w;
    }
    return std::isfinite(rho_a) && rho_a > rho0 ? rho_a : rho0;
  }

  // Every wall particle's density, in place (fluid particles untouched).
  template <class Kernel>
  void set_wall_densities(Particles& P, const double* fluid, const grid::CellList& cells, const Kernel& kernel) const {
    const int n = static_cast<int>(P.size());
    std::vector<double>& rho = P.rho;
    // the densities are written to the wall particles only, and read from fluid ones only
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a)
      if (P.kind[a] == Kind::wall) rho[a] = wall_density(P, fluid, cells, kernel, a);
  }

  // (a wall's own rates: none; it takes no part in continuity)
  template <class... T>
  void wall_side(T&&...) const {}
};

}  // namespace surfsph::sph
