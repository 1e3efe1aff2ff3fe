#pragma once
// A piston wavemaker: the paddle's boundary particles translate horizontally as X(t).
//
// First order (Biesel transfer function, e.g. Dean & Dalrymple 1991, §6):
//   H / S = m1 = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd),     X1(t) = (S/2) sin(wt),
// with w^2 = g k tanh(kd). A first-order stroke also sends a free second harmonic down the
// flume; Madsen (1971) cancels it with a second-order term (as in DualSPHysics, Altomare
// et al. 2017, Coast. Eng. 127):
//   X2(t) = [H^2 / (32 d)] (3 cosh kd / sinh^3 kd - 2 / m1) sin(2wt).
// The motion starts smoothly: X(t) = r(t) (X1 + X2) with r = (1 - cos(pi t / t_ramp)) / 2
// for t < t_ramp, 1 after; U(t) = dX/dt exactly.
#include <cmath>

namespace surfsph::sph {

// k from w^2 = g k tanh(k d) (Newton from the shallow- and deep-water guesses).
double wavenumber(double period, double depth, double g);
// H/S of a piston.
double piston_transfer(double kd);
// Amplitude of Madsen's second-order paddle motion, m.
double madsen_second_order_amplitude(double height, double k, double depth);

struct PistonMotion {
  double omega = 0;      // 2 pi / T
  double a1 = 0;         // S/2
  double a2 = 0;         // Madsen amplitude (0: first order only)
  double t_ramp = 0;     // s

  static PistonMotion make(double period, double height, double depth, double g, bool second_order, double ramp_periods);
  double position(double t) const;  // X(t), m
  double velocity(double t) const;  // U(t) = dX/dt, m/s
  double max_excursion() const { return a1 + std::abs(a2); }
};

}  // namespace surfsph::sph
