#include "analysis/spectrum.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/fftw_plan.hpp"

namespace surfsph::analysis {

double Spectrum::variance() const {
  double s = 0;
  for (double p : psd) s += p * df;
  return s;
}

Spectrum welch_psd(const std::vector<double>& y, double fs, int segment) {
  if (!(fs > 0)) throw std::invalid_argument("welch_psd: the sampling frequency must be > 0");
  if (segment < 8 || segment % 2 || std::size_t(segment) > y.size())
    throw std::invalid_argument("welch_psd: segment must be even, >= 8 and at most the series length (" + std::to_string(y.size()) + ")");
  const int n = segment, half = n / 2, step = n / 2;
  std::vector<double> window(n);
  double w2 = 0;
  for (int i = 0; i < n; ++i) {
    window[i] = 0.5 * (1 - std::cos(2 * std::numbers::pi * i / n));  // periodic Hann
    w2 += window[i] * window[i];
  }
  FftwPlan p(n);
  Spectrum s;
  s.df = fs / n;
  s.psd.assign(half + 1, 0.0);
  for (int m = 0; m <= half; ++m) s.f.push_back(m * s.df);
  for (std::size_t start = 0; start + n <= y.size(); start += step) {
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += std::isfinite(y[start + i]) ? y[start + i] : 0.0;
    mean /= n;
    for (int i = 0; i < n; ++i) p.in[i] = ((std::isfinite(y[start + i]) ? y[start + i] : 0.0) - mean) * window[i];
    p.execute();
    for (int m = 0; m <= half; ++m) {
      const double re = p.out[m][0], im = p.out[m][1];
      const double c = (m == 0 || m == half) ? 1.0 : 2.0;
      s.psd[m] += c * (re * re + im * im) / (fs * w2);
    }
    ++s.segments;
  }
  for (double& v : s.psd) v /= s.segments;
  return s;
}

SlopeFit loglog_slope(const Spectrum& s, double f_lo, double f_hi) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t m = 0; m < s.f.size(); ++m) {
    if (s.f[m] < f_lo || s.f[m] > f_hi || !(s.psd[m] > 0) || !(s.f[m] > 0)) continue;
    const double x = std::log10(s.f[m]), yv = std::log10(s.psd[m]);
    sx += x; sy += yv; sxx += x * x; sxy += x * yv;
    ++n;
  }
  SlopeFit r;
  r.points = n;
  if (n < 2) return r;
  r.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  r.intercept = (sy - r.slope * sx) / n;
  return r;
}

}  // namespace surfsph::analysis
