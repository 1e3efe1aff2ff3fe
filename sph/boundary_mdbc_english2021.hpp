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

  // The extrapolated density of wall particle a (the particles may have moved within the
  // list's skin since `cells` was built: its queries reach support + skin).
  template <class Kernel>
  double wall_density(const Particles& P, const grid::CellList& cells, const Kernel& kernel, int a) const {
    const double gx = P.x[a] + P.nx[a], gz = P.z[a] + P.nz[a];
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    cells.for_each_neighbour(gx, gz, kernel.support(), P.x, P.z, -1, [&](int b, double rx, double rz, double r2) {
      if (P.kind[b] != Kind::fluid) return;
      const double r = std::sqrt(r2), W = kernel.W(r), F = kernel.grad_factor(r);
      const double dx = -rx, dz = -rz, m = P.m[b], V = m / P.rho[b];
      A(0, 0) += V * W;      A(0, 1) += V * dx * W;      A(0, 2) += V * dz * W;
      A(1, 0) += V * dx * F; A(1, 1) += V * dx * dx * F; A(1, 2) += V * dx * dz * F;
      A(2, 0) += V * dz * F; A(2, 1) += V * dx * dz * F; A(2, 2) += V * dz * dz * F;
      rhs(0) += m * W; rhs(1) += m * dx * F; rhs(2) += m * dz * F;
    });
    double rho = rho0;
    if (std::abs(A.determinant()) >= det_min) {
      const Eigen::Vector3d s = A.partialPivLu().solve(rhs);
      rho = s(0) - s(1) * P.nx[a] - s(2) * P.nz[a];  // r_a - r_g = -(nx, nz)
    } else if (A(0, 0) > 0.0) {
      rho = rhs(0) / A(0, 0);
    }
    return std::isfinite(rho) && rho > rho0 ? rho : rho0;
  }

  // Every wall particle's density, in place (fluid particles untouched).
  template <class Kernel>
  void set_wall_densities(Particles& P, const grid::CellList& cells, const Kernel& kernel) const {
    const int n = static_cast<int>(P.size());
    std::vector<double>& rho = P.rho;
    // the densities are written to the wall particles only, and read from fluid ones only
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a)
      if (P.kind[a] == Kind::wall) rho[a] = wall_density(P, cells, kernel, a);
  }

  // (a wall's own rates: none; it takes no part in continuity)
  template <class... T>
  void wall_side(T&&...) const {}
};

}  // namespace surfsph::sph
