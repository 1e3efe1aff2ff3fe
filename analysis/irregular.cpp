#include "analysis/irregular.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace surfsph::analysis {

SpectralMoments spectral_moments(const Spectrum& s, double f_lo, double f_hi) {
  SpectralMoments m;
  for (std::size_t i = 0; i < s.f.size(); ++i) {
    const double f = s.f[i];
    if (!(f > 0) || f < f_lo || f > f_hi) continue;
    const double e = s.psd[i] * s.df;
    m.m_minus1 += e / f;
    m.m0 += e;
    m.m1 += e * f;
    m.m2 += e * f * f;
    ++m.bins;
  }
  return m;
}

double peak_frequency(const Spectrum& s, double f_lo, double f_hi, int smoothing) {
  if (smoothing < 1 || smoothing % 2 == 0) throw std::invalid_argument("peak_frequency: smoothing must be odd and >= 1");
  const std::size_t n = s.psd.size();
  const int half = smoothing / 2;
  std::vector<double> sm(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    // shrunk symmetrically at the ends
    const int k = std::min<int>({half, int(i), int(n - 1 - i)});
    double sum = 0;
    for (int j = -k; j <= k; ++j) sum += s.psd[i + j];
    sm[i] = sum / (2 * k + 1);
  }
  std::size_t best = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.f[i] > 0) || s.f[i] < f_lo || s.f[i] > f_hi) continue;
    if (best == n || sm[i] > sm[best]) best = i;
  }
  if (best == n || !(sm[best] > 0)) return waves_detail::nan;
  double f = s.f[best];
  if (best > 0 && best + 1 < n) {
    const double a = sm[best - 1], b = sm[best], c = sm[best + 1], den = a - 2 * b + c;
    if (den < 0) f += 0.5 * (a - c) / den * s.df;  // the vertex of the parabola, within half a bin
  }
  return f;
}

IrregularStats irregular_stats(const Spectrum& s, double f_lo, double f_hi, int smoothing) {
  IrregularStats r;
  r.moments = spectral_moments(s, f_lo, f_hi);
  if (r.moments.m0 > 0) {
    r.Hm0 = 4.0 * std::sqrt(r.moments.m0);
    r.Tm01 = r.moments.m0 / r.moments.m1;
    r.Tm02 = std::sqrt(r.moments.m0 / r.moments.m2);
  }
  const double fp = peak_frequency(s, f_lo, f_hi, smoothing);
  r.Tp = fp > 0 ? 1.0 / fp : IrregularStats::nan;
  return r;
}

double significant_height(const WaveStats& stats) {
  std::vector<double> h;
  for (const Wave& w : stats.wave) h.push_back(w.height);
  if (h.empty()) return waves_detail::nan;
  std::sort(h.begin(), h.end(), std::greater<>());
  const std::size_t third = std::max<std::size_t>(1, std::size_t(std::lround(h.size() / 3.0)));
  double sum = 0;
  for (std::size_t i = 0; i < third; ++i) sum += h[i];
  return sum / double(third);
}

std::vector<double> resample_uniform(const std::vector<double>& t, const std::vector<double>& y, double t0, double t_end, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("resample_uniform: dt must be > 0");
  if (t.size() != y.size()) throw std::invalid_argument("resample_uniform: t and y differ in length");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) throw std::invalid_argument("resample_uniform: t is not increasing at sample " + std::to_string(i));
  std::vector<double> out;
  if (t.empty()) return out;
  std::size_t i = 0;
  for (long j = 0;; ++j) {
    const double tj = t0 + double(j) * dt;
    if (tj > t_end + 1e-9 * dt) break;
    while (i + 1 < t.size() && t[i + 1] < tj) ++i;
    if (tj <= t.front()) {
      out.push_back(y.front());
    } else if (i + 1 >= t.size()) {
      out.push_back(y.back());
    } else {
      const double a = (tj - t[i]) / (t[i + 1] - t[i]);
      out.push_back(y[i] + a * (y[i + 1] - y[i]));
    }
  }
  return out;
}

}  // namespace surfsph::analysis
