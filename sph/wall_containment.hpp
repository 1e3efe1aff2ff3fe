#pragma once
// Fluid kept out of mDBC walls (a geometric safeguard of this code, not part of English et al.
// 2021). mDBC walls push fluid back only through the pressure extrapolated from the fluid at
// their ghost nodes (boundary_mdbc_english2021.hpp). In a thin, fast swash layer that pressure
// is about zero, and a particle can cross the wall surface and travel inside the wall layers,
// where it bounds everyone's step (h / (c + mu) against a wall particle a fraction of dx away)
// and may leave through the layers' far side. After a step, a fluid particle a whose nearest
// wall particle b sees it behind the wall surface,
//   d = (r_a - r_b - n_b / 2) . n̂_b < 0     (the surface: half-way from b to its ghost node r_b + n_b),
// is put back on the surface, r_a <- r_a - d n̂_b, and loses the part of its velocity relative
// to the wall's that points into it: u_a <- u_a - min(0, (u_a - u_b) . n̂_b) n̂_b.
// Particles in front of the surface are untouched, so still water and a wave clear of the
// walls run exactly as without it.
#include <cmath>

namespace surfsph::sph {

struct WallContainment {
  // The correction of fluid particle a at (x, z), (u, w), given its nearest wall particle's
  // position, ghost offset and velocity; returns whether it moved it.
  static bool apply(double& x, double& z, double& u, double& w, double xb, double zb, double nxb, double nzb,
                    double ub, double wb) {
    const double len = std::hypot(nxb, nzb);
    if (!(len > 0)) return false;
    const double ex = nxb / len, ez = nzb / len;
    const double d = (x - xb - 0.5 * nxb) * ex + (z - zb - 0.5 * nzb) * ez;
    if (d >= 0) return false;
    x -= d * ex;
    z -= d * ez;
    const double un = (u - ub) * ex + (w - wb) * ez;
    if (un < 0) { u -= un * ex; w -= un * ez; }
    return true;
  }
};

}  // namespace surfsph::sph
