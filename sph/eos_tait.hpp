#pragma once
// Tait equation of state (Batchelor 1967; Monaghan 1994): P = B[(rho/rho0)^gamma - 1],
// B = c0^2 rho0 / gamma. Also its sound speed and the specific internal energy
// e(rho) = ∫ P/rho^2 drho from rho0, so that kinetic + potential + internal energy is the
// conserved total of the inviscid semi-discrete equations.
#include <cmath>

namespace surfsph::sph {

struct TaitEos {
  double rho0 = 1000, c0 = 10, gamma = 7, B = 1000 * 100 / 7.0;
  TaitEos() = default;
  TaitEos(double rho0_, double c0_, double gamma_ = 7.0)
      : rho0(rho0_), c0(c0_), gamma(gamma_), B(c0_ * c0_ * rho0_ / gamma_) {}

  double ratio_pow(double rho) const {
    if (gamma == 7.0) return ratio_pow7(rho);
    return std::pow(rho / rho0, gamma);
  }
  double pressure(double rho) const { return gamma == 7.0 ? pressure7(rho) : B * (ratio_pow(rho) - 1.0); }
  double density(double p) const { return rho0 * std::pow(1.0 + p / B, 1.0 / gamma); }
  // c = sqrt(dP/drho) = c0 (rho/rho0)^((gamma-1)/2)
  double sound_speed(double rho) const {
    if (gamma == 7.0) return sound_speed7(rho);
    return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0));
  }
  // gamma = 7 (water) without the branch to std::pow, for loops that must vectorise. The
  // last product and the - 1 are one explicit fma: left to the compiler, it fused them only
  // where the code was inlined without the branch, so the same density gave two pressures.
  double ratio_pow7(double rho) const { const double r = rho / rho0, r2 = r * r; return r2 * r2 * r2 * r; }
  double pressure7(double rho) const {
    const double r = rho / rho0, r2 = r * r;
    return B * std::fma(r2 * r2 * r2, r, -1.0);
  }
  double sound_speed7(double rho) const { const double r = rho / rho0; return c0 * r * r * r; }
  double internal_energy(double rho) const {
    return B * ((ratio_pow(rho) * rho0 / rho - 1.0) / ((gamma - 1.0) * rho0) + 1.0 / rho - 1.0 / rho0);
  }
};

}  // namespace surfsph::sph
