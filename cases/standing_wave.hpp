#pragma once
// A linear standing wave in a closed rectangular tank (Lamb 1932, §§ 227, 348): the initial
// state of `[initial] type = "standing_wave"` and the analytic answer of the dissipation
// benchmark. Tank x in [0, L], flat bed at z_b, still depth d, mode m: k = m π / L and
// ω² = g k tanh(k d). With ζ = z − z_b,
//   η = a cos(kx) sin(ωt),
//   u = −a ω cosh(kζ)/sinh(kd) sin(kx) cos(ωt),   w = a ω sinh(kζ)/sinh(kd) cos(kx) cos(ωt),
// so at t = 0 the surface is flat and the whole wave energy, E = ρ g a² L / 4 per unit width,
// is kinetic.
// Viscous decay of the amplitude, a(t) = a0 exp(−γ t), at ν (Lamb 1932 § 348; Mei 1989 § 8.2):
//   interior, free-slip walls: γ_ν = 2 ν k²;
//   a no-slip bed adds its Stokes layer, γ_bed = √(νω/2) k / sinh 2kd (the layer's dissipation
//   ½ ρ √(νω/2) U_b² over the wave energy; the same for a standing as for a progressive wave);
//   the end walls' layers add a share of order d/L of that.
#include <cmath>
#include <numbers>

#include "cases/case_config.hpp"

namespace surfsph::cases {

struct StandingWave {
  double a = 0, k = 0, d = 0, omega = 0, z_bed = 0;

  static StandingWave make(double amplitude, int mode, double length, double depth, double z_bed, double g) {
    StandingWave s;
    s.a = amplitude;
    s.k = mode * std::numbers::pi / length;
    s.d = depth;
    s.z_bed = z_bed;
    s.omega = std::sqrt(g * s.k * std::tanh(s.k * depth));
    return s;
  }
  double period() const { return 2.0 * std::numbers::pi / omega; }
  double eta(double x, double t) const { return a * std::cos(k * x) * std::sin(omega * t); }
  // velocity at (x, z), time t
  void velocity(double x, double z, double t, double& u, double& w) const {
    const double zeta = z - z_bed, s = a * omega / std::sinh(k * d) * std::cos(omega * t);
    u = -s * std::cosh(k * zeta) * std::sin(k * x);
    w = s * std::sinh(k * zeta) * std::cos(k * x);
  }
  double decay_interior(double nu) const { return 2.0 * nu * k * k; }
  double decay_bed(double nu) const { return std::sqrt(0.5 * nu * omega) * k / std::sinh(2.0 * k * d); }
};

// The wave of a case with [initial] type = "standing_wave" (its flat bed and fluid block).
inline StandingWave standing_wave(const CaseConfig& c) {
  const double z_bed = c.geometry.bed.front()[1];
  return StandingWave::make(c.initial.amplitude, c.initial.mode, c.geometry.tank_length, c.still_water_level - z_bed, z_bed, c.solver.g);
}

}  // namespace surfsph::cases
