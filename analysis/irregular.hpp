#pragma once
// Irregular-wave statistics from a gauge's spectrum (e.g. Goda 2000, "Random seas and design
// of maritime structures", §2.4; IAHR/PIANC 1986 list of sea state parameters):
//   m_n  = sum_{f_lo <= f_m <= f_hi} f_m^n S(f_m) df    (the bins of a Welch spectrum),
//   Hm0  = 4 sqrt(m0),   T_m01 = m0 / m1,   T_m02 = sqrt(m0 / m2),
//   T_p  = 1 / f_p, f_p the peak of S smoothed by a centred running mean over `smoothing`
//          bins, refined by the parabola through the smoothed peak bin and its two
//          neighbours (so f_p is not tied to the bin grid);
// and from the zero up-crossing waves (waves.hpp) the significant height H_1/3, the mean of
// the highest third of the heights.
#include <cstddef>
#include <vector>

#include "analysis/spectrum.hpp"
#include "analysis/waves.hpp"

namespace surfsph::analysis {

struct SpectralMoments {
  double m_minus1 = 0, m0 = 0, m1 = 0, m2 = 0;
  int bins = 0;  // in the band
};

// Over the bins with f_lo <= f <= f_hi and f > 0.
SpectralMoments spectral_moments(const Spectrum& s, double f_lo, double f_hi);

// f_p as above (NaN where the band holds no bin with power); smoothing odd >= 1.
double peak_frequency(const Spectrum& s, double f_lo, double f_hi, int smoothing = 3);

struct IrregularStats {
  static constexpr double nan = waves_detail::nan;
  SpectralMoments moments;
  double Hm0 = nan, Tp = nan, Tm01 = nan, Tm02 = nan;
};

IrregularStats irregular_stats(const Spectrum& s, double f_lo, double f_hi, int smoothing = 3);

// H_1/3 of the waves of a zero up-crossing analysis: the mean of the round(n/3) highest
// (NaN without waves).
double significant_height(const WaveStats& stats);

// (t, y) resampled by linear interpolation at t0 + j dt for t0 + j dt <= t_end (a sample
// next to a NaN stays NaN): gauges sample at the first step at or past each interval.
// Throws std::invalid_argument for dt <= 0 or t not increasing.
std::vector<double> resample_uniform(const std::vector<double>& t, const std::vector<double>& y, double t0, double t_end, double dt);

}  // namespace surfsph::analysis
