#pragma once
// XSPH (Monaghan 1989, J. Comput. Phys. 82): particles move with a smoothed velocity,
// dr_a/dt = u_a + ε Σ_b m_b (u_b - u_a) / rhō_ab W_ab. Fluid-fluid pairs only.
#include "sph/pair.hpp"

namespace surfsph::sph {

template <class Kernel>
struct XsphMonaghan1989 {
  static constexpr bool active = true;
  double eps;
  Kernel kernel;
  void operator()(const ParticleView& P, const Self& s, const Pair& q, Acc& acc) const {
    const double f = eps * P.m[q.b] * kernel.W(q.r) / (0.5 * (s.rho + P.rho[q.b]));
    acc.xu -= f * q.ux;
    acc.xw -= f * q.uz;
  }
};

}  // namespace surfsph::sph
