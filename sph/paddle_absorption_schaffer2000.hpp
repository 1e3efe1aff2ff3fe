#pragma once
// Active wave absorption at a piston paddle (Schäffer & Klopman 2000, J. Waterway, Port, Coastal,
// Ocean Eng. 126(2); in its linear shallow-water form as DualSPHysics' AWAS, Altomare et al.
// 2017, Coast. Eng. 127).
//
// A wave travelling back towards the paddle (-x) carries u = -sqrt(g/d) eta; a paddle that
// moves with that water sends nothing back. The free surface is measured at a gauge just in
// front of the paddle, the surface the paddle is meant to make there is subtracted, and the
// paddle's velocity gets
//   u_abs   = -sqrt(g/d) (e_f - e_T), e the measured-minus-target elevation, low-passed:
//   de_f/dt = (e - e_f) / tau_f      (first order; exact for e constant between updates),
//   e_T     = the mean of e over the last wave period T (zero before t = 0): what is steady in
//             the error is no returning wave (a set-down, the mass a steep wave carries away
//             from the paddle would each walk the paddle off: docs/validation/wavemaker.md);
//             the mean over a whole period leaves the period's harmonics alone,
//   u_drift = -D / tau_d             (pulls the correction offset D back to zero: the paddle
//                                     does not wander with what is left),
//   X(t) = X_target(t) + D(t),  U(t) = U_target(t) + u_corr,  u_corr = u_abs + u_drift,
// u_corr constant between updates, D(t) = D_k + u_corr (t - t_k) clamped to |D| <= D_max (the
// case builds the bed behind the paddle as far as the target plus D_max can take it).
// The gauge moves with the paddle, a distance x_g in front of its face: a reflected wave reaches
// the face x_g / sqrt(g d) after it passes the gauge, and a filter time tau_f = x_g / sqrt(g d)
// delays the correction by as much (to first order in omega tau_f): the case's default.
//
// The target surface at the gauge's mean position x = x_g (first order, plus Stokes' bound
// second harmonic where the paddle makes it with Madsen's correction), with the paddle's ramp
// r(t) (sph/piston_wavemaker.hpp):
//   eta_T(x, t) = r(t) [ (H/2) cos(wt - kx) + (k H^2 / 16) cosh kd (2 + cosh 2kd) / sinh^3 kd cos 2(wt - kx) ]
// (Dean & Dalrymple 1991, §6 and §11; X = (S/2) sin wt makes the crest when U is largest).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "sph/piston_wavemaker.hpp"

namespace surfsph::sph {

// The surface a regular piston wave makes, eta_T(x, t) above.
struct TargetWave {
  double omega = 0, k = 0, a1 = 0, a2 = 0;  // a1 = H/2, a2 = the bound harmonic's amplitude (0: first order)
  double t_ramp = 0;
  static TargetWave make(double period, double height, double depth, double g, bool second_order, double ramp_periods);
  double eta(double x, double t) const;
};

struct AbsorptionParams {
  double depth = 0, g = 9.81;  // still-water depth at the paddle, m; gravity, m/s^2
  double filter_time = 0;      // tau_f, s (0: no filter)
  double drift_time = 0;       // tau_d, s (> 0)
  double max_offset = 0;       // D_max, m (> 0)
  int mean_samples = 0;        // updates in one wave period, for e_T (0: no mean removed)
};

// The paddle the integrators move: a target motion, and (when absorbing) the correction.
class Paddle {
 public:
  explicit Paddle(const PistonMotion& target) : target_(target) {}
  Paddle(const PistonMotion& target, const AbsorptionParams& a) : target_(target), abs_(a) {
    s_.recent.assign(static_cast<std::size_t>(std::max(0, a.mean_samples)), 0.0);
  }

  bool absorbing() const { return abs_.has_value(); }
  const PistonMotion& target() const { return target_; }
  // X(t) and U(t) for t at or after the last update (the stages of the next step).
  double position(double t) const { return abs_ ? target_.position(t) + offset(t) : target_.position(t); }
  double velocity(double t) const { return abs_ ? target_.velocity(t) + (clamped(t) ? 0.0 : s_.u_corr) : target_.velocity(t); }
  // How far the correction can move the paddle beyond the target (the geometry's reach).
  double max_excursion() const { return target_.max_excursion() + (abs_ ? abs_->max_offset : 0.0); }

  // The gauge's level in still water (t = 0): its zero, so a bias of the surface finder does
  // not read as a wave.
  void calibrate(double level) { s_.reference = level; }
  // One update at time t (not before the last one) from the gauge's level (same datum as
  // calibrate()) and the target surface there, m. Sets u_corr until the next update.
  void update(double t, double level, double target_eta);
  double offset(double t) const;  // D(t), m
  double correction_velocity() const { return s_.u_corr; }

  // What a checkpoint keeps (restarts continue bit for bit).
  struct State {
    double t_update = 0, offset = 0, u_corr = 0, filtered = 0;
    std::int64_t updates = 0;
    double reference = 0;              // calibrate()'s level
    std::int64_t clamped_updates = 0;  // updates that found |D| at D_max
    double max_abs_offset = 0;         // the largest |D| at an update
    double last_error = 0;             // the last update's measured minus target elevation, m
    double mean = 0;                   // e_T
    std::vector<double> recent;        // the last mean_samples errors, oldest at `next`
    std::int64_t next = 0;
  };
  const State& state() const { return s_; }
  State& state() { return s_; }
  std::vector<double> state_values() const;
  void restore(const std::vector<double>& v);  // throws std::invalid_argument on a wrong size

 private:
  double unclamped(double t) const { return s_.offset + s_.u_corr * (t - s_.t_update); }
  bool clamped(double t) const { return std::abs(unclamped(t)) > abs_->max_offset; }

  PistonMotion target_;
  std::optional<AbsorptionParams> abs_;
  State s_;
};

}  // namespace surfsph::sph
