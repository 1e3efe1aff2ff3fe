#pragma once
// Wave statistics from a free-surface series eta(t) at a gauge (SPEC §4): zero up-crossing
// heights and periods, set-up, crest and trough envelopes, rms; harmonic amplitudes at a known
// frequency; the front steepness that marks breaking.
//
// The series: t (s) increasing, not necessarily uniform (gauges sample at the first step at
// or past each 0.01 s); eta (m) relative to the still-water level, NaN where the gauge is dry.
// Statistics are taken over the samples with t >= t_start (the warm-up is left out).
//
// Zero up-crossing, as done here:
//  1. eta is smoothed by a centred running mean of `smoothing` samples (default 3, 0.03 s at
//     100 Hz: it attenuates a 2.42 s wave by 2e-4 and a 0.2 s feature by 3 %, and it cuts
//     the noise that inflates max - min: with white noise of sigma = 5 % of the amplitude the
//     raw heights read 8 % high, the smoothed ones 4 %; tests/test_waves.cpp). The sample times are
//     averaged with the same weights. A mean that touches a NaN is NaN.
//     Everything below (set-up, rms and envelopes included) is of the smoothed series.
//  2. The reference level is the mean of eta over the window (the set-up); crossings are of
//     eta - mean.
//  3. Hysteresis against noise: an up-crossing counts only once the signal, having been
//     below -delta, rises above +delta; its time is the last zero up-crossing before that
//     (linear interpolation between the two samples around it). delta = hysteresis x the
//     standard deviation of eta over the window (default 0.2: 0.14 a for a sine of
//     amplitude a). So a wave needs a height above 2 delta to count, and noise near the mean
//     level does not multiply the crossings.
//  4. A wave runs from one up-crossing to the next; H = max - min of eta within it, its
//     crest = max, trough = min (elevations relative to still water), T = the time between
//     the crossings.
//  5. Dry samples (NaN): a wave with a NaN sample is dropped, and so is any crossing whose
//     neighbouring samples are NaN; the hysteresis state restarts after a dry stretch, so
//     the waves on either side of it are kept. The window's mean, rms and envelopes are over
//     its wet samples (at a swash gauge they describe the wet phase only).
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace surfsph::analysis {

namespace waves_detail {
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

struct WaveOptions {
  int smoothing = 3;        // running-mean samples (odd; 1 = the raw series)
  double hysteresis = 0.2;  // half-band of the crossing trigger, in standard deviations of eta
};

// One zero up-crossing wave. Indices are into the caller's t and eta.
struct Wave {
  double t_begin = 0, t_end = 0;  // the up-crossings that bound it
  double height = 0, crest = 0, trough = 0;
  double t_crest = 0, t_trough = 0;
  std::size_t i_begin = 0, i_end = 0;  // samples inside [t_begin, t_end]: i_begin .. i_end - 1
  std::size_t i_crest = 0, i_trough = 0;
  bool follows_previous = false;  // starts where the previous wave in the list ends (no gap)
  double period() const { return t_end - t_begin; }
};

struct WaveStats {
  static constexpr double nan = waves_detail::nan;
  std::size_t waves = 0;                             // complete waves after t_start
  double H_mean = nan, H_std = nan, H_rms = nan, H_max = nan;  // heights; H_std: sample std (n - 1)
  double T_mean = nan;                               // mean zero up-crossing period
  double setup = nan;                                // mean eta over the window
  double crest = nan, trough = nan;                  // envelopes: max and min eta over the window
  double crest_mean = nan, trough_mean = nan;        // mean per-wave crest and trough
  double eta_rms = nan;                              // rms of eta - mean over the window
  std::size_t samples = 0, wet_samples = 0;          // in the window
  std::vector<Wave> wave;                            // per wave, in time order
  WaveOptions options;                               // as analysed (front_steepness smooths alike)
  double H_scatter() const { return H_std / H_mean; }  // period-to-period steadiness
};

// Zero up-crossing analysis of (t, eta) over t >= t_start, as described above. Throws
// std::invalid_argument if t and eta differ in length, t is not increasing, or the options are bad.
WaveStats zero_upcrossing(const std::vector<double>& t, const std::vector<double>& eta, double t_start,
                          const WaveOptions& options = {});

// Least-squares fit of eta ~ a0 + sum_{n=1..N} (a_n cos 2 pi n f t + b_n sin 2 pi n f t) over
// the wet samples with t >= t_start. Returns N + 1 values: [0] = a0, [n] = sqrt(a_n^2 + b_n^2),
// the amplitude of harmonic n. NaNs if fewer than 2N + 2 samples (or a singular fit).
std::vector<double> harmonic_amplitudes(const std::vector<double>& t, const std::vector<double>& eta, double f, double t_start,
                                        int n_harmonics = 3);

// Front steepness, a breaking criterion from the gauge series alone. For each wave, the
// steepest rise rate r = max d eta/dt on the front of its crest (from the trough of the
// preceding wave, if the two are contiguous, else from the wave's up-crossing, to the crest)
// is turned into a front slope angle theta = atan(r / c), with c = sqrt(g (d + crest)) the
// celerity of a bore or solitary wave of that crest in still depth d: for a wave of permanent
// form passing at c, d eta/dx = -(1/c) d eta/dt, so theta is the front's angle to the horizontal.
// The derivative is a central difference of the smoothed series (stats.options.smoothing) on
// its averaged sample times, which is exact on a linear front. The sampling caps what can be
// measured: a step of height H reads at most r = H/(3 dt) after 3-sample smoothing
// (dt = 0.01 s, H = 0.1 m: 3.3 m/s, 67 deg for c = 1.4 m/s), so angles above about 60 deg
// mean "as steep as the sampling can show".
struct FrontSteepness {
  std::vector<double> angle_deg;  // per wave of the stats (NaN where the front is not resolved)
  std::vector<double> rise_rate;  // r, m/s
  double median_deg = waves_detail::nan;  // over the waves with an angle
};
// `stats` must come from zero_upcrossing() on the same t and eta.
FrontSteepness front_steepness(const std::vector<double>& t, const std::vector<double>& eta, const WaveStats& stats,
                               double still_depth, double g = 9.81);

// Breaking onset: the first gauge, in order of x, whose median front angle exceeds
// threshold_deg (60: the "front steeper than 60 degrees" of the reference codes). Returns its
// index into the arguments (which need not be sorted), or nothing. NaN angles never exceed.
inline constexpr double kBreakingAngleDeg = 60;
std::optional<std::size_t> breaking_onset(const std::vector<double>& x, const std::vector<double>& median_angle_deg,
                                          double threshold_deg = kBreakingAngleDeg);

// The centred running mean of step 1 (exposed for tests and plots): values and times.
void running_mean(const std::vector<double>& t, const std::vector<double>& eta, int samples, std::vector<double>& t_out,
                  std::vector<double>& eta_out);

}  // namespace surfsph::analysis
