#pragma once
// A piston wavemaker: the paddle's boundary particles translate horizontally as X(t).
//
// First order (Biesel transfer function, e.g. Dean & Dalrymple 1991, §6):
//   H / S = m1 = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd),     X1(t) = (S/2) sin(wt),
// with w^2 = g k tanh(kd). A first-order stroke also sends a free second harmonic down the
// flume; Madsen (1971) cancels it with a second-order term (as in DualSPHysics, Altomare
// et al. 2017, Coast. Eng. 127):
//   X2(t) = [H^2 / (32 d)] (3 cosh kd / sinh^3 kd - 2 / m1) sin(2wt).
//
// Irregular waves (a JONSWAP sea, sph/jonswap_spectrum.hpp): each wave component
// a_i cos(w_i t + phi_i) is made by its own first-order stroke, X_i = a_i / m1(k_i d), so
//   X(t) = sum_i X_i sin(w_i t + phi_i).
// No second-order correction: Madsen's term is for one regular wave (it cancels the free
// second harmonic of one frequency, with H the regular height); an irregular sea needs the
// sum- and difference-frequency transfer functions of every pair of components (Schaeffer
// 1996, J. Waterway Port Coastal Ocean Eng. 122), not built. First-order generation is right
// where second-order Stokes theory is small, Ursell numbers Hm0 Lp^2 / d^3 well below 26;
// beyond that the paddle also makes spurious free harmonics and long waves.
//
// Both are a list of components {amplitude X_i, omega w_i, phase phi_i} (regular waves:
// {S/2, w, 0} and {X2, 2w, 0}). The motion starts smoothly: X(t) = r(t) sum_i X_i
// sin(w_i t + phi_i) with r = (1 - cos(pi t / t_ramp)) / 2 for t < t_ramp, 1 after;
// U(t) = dX/dt exactly.
#include <cmath>
#include <vector>

#include "sph/jonswap_spectrum.hpp"

namespace surfsph::sph {

// k from w^2 = g k tanh(k d) (Newton from the shallow- and deep-water guesses).
double wavenumber(double period, double depth, double g);
// Linear theory's group velocity c_g = (w/k) (1 + 2kd / sinh 2kd) / 2, m/s.
double group_velocity(double period, double depth, double g);
// H/S of a piston.
double piston_transfer(double kd);
// Amplitude of Madsen's second-order paddle motion, m.
double madsen_second_order_amplitude(double height, double k, double depth);

struct PistonComponent {
  double amplitude = 0;  // X_i, m
  double omega = 0;      // w_i, rad/s
  double phase = 0;      // phi_i, rad
};

struct PistonMotion {
  std::vector<PistonComponent> components;
  double t_ramp = 0;     // s
  bool harmonics = false;  // make(): components {a1, w, 0}, {a2, 2w, 0}, summed as a1 sin(wt) + a2 sin(2wt)

  // Regular waves: the first-order stroke at 2 pi / period and Madsen's term at twice that
  // (amplitude 0 without second_order).
  static PistonMotion make(double period, double height, double depth, double g, bool second_order, double ramp_periods);
  // A JONSWAP sea's components through the transfer function; the ramp is ramp_periods x tp.
  static PistonMotion make_jonswap(const JonswapSea& sea, double depth, double g, double ramp_periods);
  double position(double t) const;  // X(t), m
  double velocity(double t) const;  // U(t) = dX/dt, m/s
  double max_excursion() const;     // sum_i |X_i|: a bound on |X(t)|
};

}  // namespace surfsph::sph
