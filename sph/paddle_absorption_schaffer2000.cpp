#include "sph/paddle_absorption_schaffer2000.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

namespace surfsph::sph {

TargetWave TargetWave::make(double period, double height, double depth, double g, bool second_order, double ramp_periods) {
  TargetWave w;
  w.omega = 2.0 * std::numbers::pi / period;
  w.k = wavenumber(period, depth, g);
  w.a1 = 0.5 * height;
  if (second_order) {
    const double kd = w.k * depth, s = std::sinh(kd);
    w.a2 = w.k * height * height / 16.0 * std::cosh(kd) * (2.0 + std::cosh(2.0 * kd)) / (s * s * s);
  }
  w.t_ramp = ramp_periods * period;
  return w;
}

double TargetWave::eta(double x, double t) const {
  if (t <= 0) return 0.0;
  const double phase = omega * t - k * x;
  const double e = a1 * std::cos(phase) + a2 * std::cos(2.0 * phase);
  if (t >= t_ramp) return e;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / t_ramp)) * e;
}

double Paddle::offset(double t) const {
  if (!abs_) return 0.0;
  return std::clamp(unclamped(t), -abs_->max_offset, abs_->max_offset);
}

void Paddle::update(double t, double level, double target_eta) {
  if (!abs_) return;
  const AbsorptionParams& a = *abs_;
  const double d_now = offset(t);
  const double e = (level - s_.reference) - target_eta;
  const double dt = t - s_.t_update;
  // the exact first-order response to e held over dt (a step of any length stays stable)
  const double blend = a.filter_time > 0 ? -std::expm1(-dt / a.filter_time) : 1.0;
  s_.filtered += blend * (e - s_.filtered);
  if (!s_.recent.empty()) {  // summed afresh in a fixed order: a restart continues bit for bit
    s_.recent[static_cast<std::size_t>(s_.next)] = e;
    s_.next = (s_.next + 1) % static_cast<std::int64_t>(s_.recent.size());
    double sum = 0;
    for (double x : s_.recent) sum += x;
    s_.mean = sum / static_cast<double>(s_.recent.size());
  }
  if (std::abs(d_now) >= a.max_offset) ++s_.clamped_updates;
  s_.max_abs_offset = std::max(s_.max_abs_offset, std::abs(d_now));
  s_.last_error = e;
  s_.offset = d_now;
  s_.t_update = t;
  s_.u_corr = -std::sqrt(a.g / a.depth) * (s_.filtered - s_.mean) - d_now / a.drift_time;
  ++s_.updates;
}

std::vector<double> Paddle::state_values() const {
  std::vector<double> v{s_.t_update, s_.offset, s_.u_corr, s_.filtered, double(s_.updates), s_.reference, double(s_.clamped_updates),
                        s_.max_abs_offset, s_.last_error, s_.mean, double(s_.next)};
  v.insert(v.end(), s_.recent.begin(), s_.recent.end());
  return v;
}

void Paddle::restore(const std::vector<double>& v) {
  const std::size_t n = 11 + s_.recent.size();
  if (v.size() != n) throw std::invalid_argument("paddle state: " + std::to_string(n) + " values expected, got " + std::to_string(v.size()));
  s_.t_update = v[0]; s_.offset = v[1]; s_.u_corr = v[2]; s_.filtered = v[3];
  s_.updates = static_cast<std::int64_t>(v[4]);
  s_.reference = v[5];
  s_.clamped_updates = static_cast<std::int64_t>(v[6]);
  s_.max_abs_offset = v[7];
  s_.last_error = v[8];
  s_.mean = v[9];
  s_.next = static_cast<std::int64_t>(v[10]);
  std::copy(v.begin() + 11, v.end(), s_.recent.begin());
}

}  // namespace surfsph::sph
