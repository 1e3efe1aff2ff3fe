#include "sph/piston_wavemaker.hpp"

#include <numbers>
#include <stdexcept>

namespace surfsph::sph {

double wavenumber(double period, double depth, double g) {
  if (!(period > 0 && depth > 0 && g > 0)) throw std::invalid_argument("wavenumber: period, depth and g must be > 0");
  const double w = 2.0 * std::numbers::pi / period;
  // Newton from the larger of the deep- and shallow-water answers
  double k = std::max(w * w / g, w / std::sqrt(g * depth));
  for (int i = 0; i < 100; ++i) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - w * w;
    const double df = g * th + g * k * depth * (1.0 - th * th);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) < 1e-14 * k) break;
  }
  return k;
}

double group_velocity(double period, double depth, double g) {
  const double k = wavenumber(period, depth, g), kd = k * depth;
  return 0.5 * (2.0 * std::numbers::pi / period / k) * (1.0 + 2.0 * kd / std::sinh(2.0 * kd));
}

double piston_transfer(double kd) { return 2.0 * (std::cosh(2 * kd) - 1.0) / (std::sinh(2 * kd) + 2 * kd); }

double madsen_second_order_amplitude(double height, double k, double depth) {
  const double kd = k * depth, s = std::sinh(kd);
  return height * height / (32.0 * depth) * (3.0 * std::cosh(kd) / (s * s * s) - 2.0 / piston_transfer(kd));
}

PistonMotion PistonMotion::make(double period, double height, double depth, double g, bool second_order, double ramp_periods) {
  const double k = wavenumber(period, depth, g);
  PistonMotion m;
  const double omega = 2.0 * std::numbers::pi / period;
  m.components = {{0.5 * height / piston_transfer(k * depth), omega, 0.0},
                  {second_order ? madsen_second_order_amplitude(height, k, depth) : 0.0, 2 * omega, 0.0}};
  m.t_ramp = ramp_periods * period;
  m.harmonics = true;
  return m;
}

PistonMotion PistonMotion::make_jonswap(const JonswapSea& sea, double depth, double g, double ramp_periods) {
  PistonMotion m;
  for (const WaveComponent& c : jonswap_components(sea).components) {
    const double kd = wavenumber(1.0 / c.f, depth, g) * depth;
    m.components.push_back({c.amplitude / piston_transfer(kd), 2.0 * std::numbers::pi * c.f, c.phase});
  }
  m.t_ramp = ramp_periods * sea.tp;
  return m;
}

namespace {

// Regular waves keep the functions of the two-harmonic paddle they replaced, word for word
// (the compiler contracts the same operations alike): regular runs stay bit-identical.
double harmonic_position(double a1, double a2, double omega, double t_ramp, double t) {
  const double x = a1 * std::sin(omega * t) + a2 * std::sin(2 * omega * t);
  if (t >= t_ramp) return x;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / t_ramp)) * x;
}

double harmonic_velocity(double a1, double a2, double omega, double t_ramp, double t) {
  const double x = a1 * std::sin(omega * t) + a2 * std::sin(2 * omega * t);
  const double v = a1 * omega * std::cos(omega * t) + 2 * a2 * omega * std::cos(2 * omega * t);
  if (t >= t_ramp) return v;
  const double r = 0.5 * (1.0 - std::cos(std::numbers::pi * t / t_ramp));
  const double dr = 0.5 * std::numbers::pi / t_ramp * std::sin(std::numbers::pi * t / t_ramp);
  return r * v + dr * x;
}

}  // namespace

double PistonMotion::position(double t) const {
  if (t <= 0) return 0.0;
  if (harmonics) return harmonic_position(components[0].amplitude, components[1].amplitude, components[0].omega, t_ramp, t);
  double x = 0.0;
  for (const PistonComponent& c : components) x += c.amplitude * std::sin(c.omega * t + c.phase);
  if (t >= t_ramp) return x;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / t_ramp)) * x;
}

double PistonMotion::velocity(double t) const {
  if (t <= 0) return 0.0;
  if (harmonics) return harmonic_velocity(components[0].amplitude, components[1].amplitude, components[0].omega, t_ramp, t);
  double x = 0.0, v = 0.0;
  for (const PistonComponent& c : components) {
    const double arg = c.omega * t + c.phase;
    x += c.amplitude * std::sin(arg);
    v += c.amplitude * c.omega * std::cos(arg);
  }
  if (t >= t_ramp) return v;
  const double r = 0.5 * (1.0 - std::cos(std::numbers::pi * t / t_ramp));
  const double dr = 0.5 * std::numbers::pi / t_ramp * std::sin(std::numbers::pi * t / t_ramp);
  return r * v + dr * x;
}

double PistonMotion::max_excursion() const {
  double s = 0.0;
  for (const PistonComponent& c : components) s += std::abs(c.amplitude);
  return s;
}

}  // namespace surfsph::sph
