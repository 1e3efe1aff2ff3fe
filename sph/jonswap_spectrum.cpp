#include "sph/jonswap_spectrum.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace surfsph::sph {

double jonswap_density(double f, double hs, double tp, double gamma) {
  if (!(f > 0)) return 0.0;
  const double fp = 1.0 / tp, x = f / fp;
  const double sigma = f <= fp ? 0.07 : 0.09;
  const double r = std::exp(-(f - fp) * (f - fp) / (2.0 * sigma * sigma * fp * fp));
  const double a_gamma = 1.0 - 0.287 * std::log(gamma);
  return a_gamma * (5.0 / 16.0) * hs * hs * std::pow(fp, 4) * std::pow(f, -5) * std::exp(-1.25 * std::pow(x, -4)) * std::pow(gamma, r);
}

JonswapComponents jonswap_components(const JonswapSea& sea) {
  if (!(sea.hm0 > 0) || !std::isfinite(sea.hm0)) throw std::invalid_argument("jonswap: hm0 must be > 0");
  if (!(sea.tp > 0) || !std::isfinite(sea.tp)) throw std::invalid_argument("jonswap: tp must be > 0");
  if (!(sea.gamma >= 1 && sea.gamma <= 20)) throw std::invalid_argument("jonswap: gamma must be in [1, 20]");
  if (sea.components < 1) throw std::invalid_argument("jonswap: components must be >= 1");
  if (!(sea.f_min_factor > 0 && sea.f_min_factor < 1 && sea.f_max_factor > 1 && std::isfinite(sea.f_max_factor)))
    throw std::invalid_argument("jonswap: need 0 < f_min_factor < 1 < f_max_factor");
  JonswapComponents out;
  const double f_lo = sea.f_min_factor / sea.tp, f_hi = sea.f_max_factor / sea.tp;
  out.df = (f_hi - f_lo) / sea.components;
  std::mt19937_64 rng(sea.seed);
  double m0 = 0;
  for (int i = 0; i < sea.components; ++i) {
    WaveComponent c;
    c.f = f_lo + (i + 0.5) * out.df;
    c.amplitude = std::sqrt(2.0 * jonswap_density(c.f, sea.hm0, sea.tp, sea.gamma) * out.df);
    c.phase = 2.0 * std::numbers::pi * (double(rng() >> 11) * 0x1.0p-53);
    m0 += 0.5 * c.amplitude * c.amplitude;
    out.components.push_back(c);
  }
  const double target = (sea.hm0 / 4) * (sea.hm0 / 4);
  if (!(m0 > 0)) throw std::invalid_argument("jonswap: the band holds no energy");
  out.scale = std::sqrt(target / m0);
  for (WaveComponent& c : out.components) c.amplitude *= out.scale;
  return out;
}

}  // namespace surfsph::sph
