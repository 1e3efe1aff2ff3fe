#pragma once
// Incident and reflected waves from gauges on a flat bed of still depth d.
//
// At gauge p (position x_p) and angular frequency w, the free-surface elevation of linear
// waves is the sum of an incident wave running in +x and a reflected one running in -x:
//   eta_p(t) = Re[(Z_I e^{-i k x_p} + Z_R e^{+i k x_p}) e^{i w t}] + noise,
// with k from w^2 = g k tanh(k d). The complex amplitude B_p of eta_p at w (a Fourier
// coefficient, or a least-squares fit at a known frequency) gives, for each w,
//   B_p = Z_I e^{-i k x_p} + Z_R e^{+i k x_p} + e_p.
//  - Two gauges, Goda & Suzuki (1976, "Estimation of incident and reflected waves in random
//    wave experiments", Proc. 15th ICCE), the exact solution, D x = x_2 - x_1:
//      Z_I = (B_1 e^{i k x_2} - B_2 e^{i k x_1}) / (2 i sin k D x),
//      Z_R = (B_2 e^{-i k x_1} - B_1 e^{-i k x_2}) / (2 i sin k D x).
//    It is singular where sin k D x = 0 (D x = n L / 2); Goda & Suzuki keep
//    0.05 < D x / L < 0.45.
//  - Three or more gauges, Mansard & Funke (1980, "The measurement of incident and reflected
//    spectra using a least squares method", Proc. 17th ICCE): Z_I, Z_R minimise
//    sum_p |e_p|^2, the normal equations
//      [ P          S ] [Z_I]   [ sum_p B_p e^{+i k x_p} ]
//      [ conj(S)    P ] [Z_R] = [ sum_p B_p e^{-i k x_p} ],   S = sum_p e^{+2 i k x_p}.
//    Their rules for the spacing (x_12 from gauge 1 to 2, x_13 from 1 to 3, L the wavelength):
//    x_12 = L/10, L/6 < x_13 < L/3, x_13 != L/5 and x_13 != 3L/10.
//  Both are conditioned by D = 1 - |S|^2 / P^2 = det / P^2 (0 singular, 1 best); with two
//  gauges D = sin^2 k D x, so Goda & Suzuki's band is D >= sin^2(0.1 pi) = 0.0955. The same
//  bound is used for any number of gauges: frequencies with D below it are excluded.
//
// Regular waves: B_p is the least-squares complex amplitude at the wave frequency f
// (eta ~ a0 + sum_{n=1..3} Re[B_n e^{i 2 pi n f t}], the mean and two harmonics fitted with it
// so that they do not leak into it over a window of unwhole periods); H_I = 2|Z_I|,
// H_R = 2|Z_R|, K_r = H_R / H_I.
//
// Irregular waves: the gauges' series (uniform, same times) are cut into segments of
// `segment` samples overlapping by half, each with its mean removed and a Hann window,
// transformed (FFTW r2c), solved at each bin for Z_I and Z_R, and their power summed as in
// welch_psd (spectrum.hpp) into incident and reflected spectra S_I(f), S_R(f). Over the
// valid band (f_lo <= f <= f_hi, D >= the bound):
//   m0_I = sum S_I df,  m0_R = sum S_R df,  Hm0_I = 4 sqrt(m0_I), Hm0_R = 4 sqrt(m0_R),
//   K_r = sqrt(m0_R / m0_I).
// Bound (second-order) waves do not obey the linear dispersion relation and are read as
// partly incident, partly reflected: the method holds for linear waves.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "analysis/spectrum.hpp"

namespace surfsph::analysis {

// sin^2(0.1 pi): Goda & Suzuki's 0.05 < D x / L < 0.45 for two gauges, as a bound on D.
double reflection_min_conditioning();

// D = 1 - |sum_p e^{2 i k x_p}|^2 / P^2 for wavenumber k and the gauges' x.
double reflection_conditioning(const std::vector<double>& x, double k);

struct RegularReflection {
  double H_incident = 0, H_reflected = 0, Kr = 0;  // m, m, -
  double k = 0;                                     // 1/m at the wave frequency
  double conditioning = 0;                          // D (above)
  std::string method;                               // "Goda & Suzuki 1976" or "Mansard & Funke 1980"
};

// Regular waves of frequency f (Hz) and wavenumber k: t shared by the gauges (increasing,
// not necessarily uniform), eta[p] at x[p], over the samples with t >= t_start where every
// gauge is wet. Throws std::invalid_argument for fewer than two gauges, series of other
// lengths, or too few samples.
RegularReflection reflection_regular(const std::vector<double>& x, const std::vector<double>& t,
                                     const std::vector<std::vector<double>>& eta, double f, double k, double t_start);

struct IrregularReflection {
  Spectrum incident, reflected;          // S_I, S_R on the bins f = m df (0 outside [f_lo, f_hi] and where excluded)
  std::vector<bool> valid;               // per bin: in the band and D >= the bound
  std::vector<std::array<double, 2>> excluded;  // the band's excluded frequency ranges [f_a, f_b] (bin centres)
  double excluded_energy_fraction = 0;   // of the gauges' mean spectrum over the band, in the excluded bins
  double f_lo = 0, f_hi = 0;
  double m0_incident = 0, m0_reflected = 0;
  double Hm0_incident = 0, Hm0_reflected = 0, Kr = 0;
  std::string method;
};

// Irregular waves: eta[p] at x[p], uniform at fs (Hz), the same length; NaN samples (a dry
// gauge) are set to 0, as in welch_psd. wavenumber(f) gives k (1/m) at f (Hz) for the bed's
// depth. Throws std::invalid_argument for fewer than two gauges, series of other lengths, a
// bad segment (as welch_psd) or a band without a bin.
IrregularReflection reflection_irregular(const std::vector<double>& x, const std::vector<std::vector<double>>& eta, double fs,
                                         int segment, double f_lo, double f_hi, const std::function<double(double)>& wavenumber);

}  // namespace surfsph::analysis
