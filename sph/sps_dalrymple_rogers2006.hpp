#pragma once
// Sub-particle-scale (SPS) turbulence: a Smagorinsky closure with Favre filtering, in the
// form of Dalrymple & Rogers (2006, Coast. Eng. 53), SPEC §2:
//   tau_ij / rho = 2 nu_t (S_ij - S_kk delta_ij / 3) - (2/3) C_I Dl^2 |S|^2 delta_ij,
//   nu_t = (C_s Dl)^2 |S|,  |S| = sqrt(2 S_ij S_ij),  Dl = dx,
// with S_ij from the SPH velocity gradient grad u_a = sum_b V_b (u_b - u_a) grad_a W_ab over
// every neighbour (walls and the paddle with their own velocities), and in the momentum
// equation du_a/dt += sum_b m_b (tau_a / rho_a^2 + tau_b / rho_b^2) . grad_a W_ab.
// The stress lags one force evaluation, as in DualSPHysics: each evaluation gathers grad u
// alongside the forces and leaves tau (stored as tau/rho) in the particles for the next one,
// so SPS costs no neighbour pass of its own; wall particles carry none.
#include <cmath>

#include "sph/laminar_viscosity_lo_shao2002.hpp"
#include "sph/pair.hpp"

namespace surfsph::sph {

struct SpsDalrympleRogers2006 {
  double cs_dl2;  // (C_s Dl)^2
  double ci_dl2;  // C_I Dl^2

  // tau/rho (m^2/s^2) and nu_t from the velocity gradient (ux = du/dx, uz = du/dz, ...).
  void stress(double ux, double uz, double wx, double wz, double& txx, double& txz, double& tzz, double& nu_t) const {
    const double sxz = 0.5 * (uz + wx);
    const double s2 = 2.0 * (ux * ux + wz * wz + 2.0 * sxz * sxz);  // |S|^2
    nu_t = cs_dl2 * std::sqrt(s2);
    const double third_div = (ux + wz) / 3.0, iso = (2.0 / 3.0) * ci_dl2 * s2;
    txx = 2.0 * nu_t * (ux - third_div) - iso;
    tzz = 2.0 * nu_t * (wz - third_div) - iso;
    txz = 2.0 * nu_t * sxz;
  }

  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    const auto a = s.a; const auto b = q.b;
    const double ia = s.inv_rho, ib = P.inv_rho[b];  // tau/rho^2 = (tau/rho) / rho
    const double txx = P.tau_xx[a] * ia + P.tau_xx[b] * ib, txz = P.tau_xz[a] * ia + P.tau_xz[b] * ib,
                 tzz = P.tau_zz[a] * ia + P.tau_zz[b] * ib;
    const double gx = q.F * q.rx, gz = q.F * q.rz, mb = P.m[b];
    acc.ax += mb * (txx * gx + txz * gz);
    acc.az += mb * (txz * gx + tzz * gz);
  }
};

// Laminar viscosity plus SPS, as the seed study ran it: the viscosity policy the scheme
// gets when a case asks for "laminar+sps".
struct LaminarSps {
  static constexpr bool active = true;
  static constexpr bool needs_stress = true;  // the scheme keeps tau (lagged one evaluation)
  LaminarViscosityLoShao2002 laminar;
  SpsDalrympleRogers2006 sps;
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    laminar(P, s, q, acc);
    sps(P, s, q, acc);
  }
};

}  // namespace surfsph::sph
