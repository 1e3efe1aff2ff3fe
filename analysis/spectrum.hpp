#pragma once
// Power spectra of turbulent fluctuations (SPEC §4): Welch's method with FFTW.
//
// The series is cut into segments of `segment` samples overlapping by half; each segment has
// its mean removed, is multiplied by a Hann window and transformed (FFTW r2c). The one-sided
// power spectral density is
//   P(f_m) = c |X_m|^2 / (fs sum_n w_n^2),  c = 1 at f = 0 and at Nyquist, 2 in between,
// averaged over the segments, so that sum_m P(f_m) df = the variance of the signal
// (Parseval, up to the window's leakage). NaN samples (a dry point) are set to 0 before the
// transform: a fluctuation that is not there carries no energy.
#include <vector>

namespace surfsph::analysis {

struct Spectrum {
  std::vector<double> f, psd;  // Hz, (units of y)^2 / Hz
  int segments = 0;
  double df = 0;
  double variance() const;     // sum psd df (over f > 0 and the DC bin)
};

// fs: sampling frequency (Hz); segment: samples per segment (even, >= 8, at most the length).
Spectrum welch_psd(const std::vector<double>& y, double fs, int segment);

// Least-squares slope of log10 psd against log10 f over f_lo <= f <= f_hi (bins with psd > 0).
struct SlopeFit {
  double slope = 0, intercept = 0;
  int points = 0;
};
SlopeFit loglog_slope(const Spectrum& s, double f_lo, double f_hi);

}  // namespace surfsph::analysis
