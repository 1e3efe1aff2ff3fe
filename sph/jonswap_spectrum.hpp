#pragma once
// The JONSWAP spectrum (Hasselmann et al. 1973) with the DNV normalisation (DNV-RP-C205,
// 2010, §3.5.5), in frequency f (Hz):
//   S(f) = A_g (5/16) Hs^2 fp^4 f^-5 exp(-(5/4) (f/fp)^-4) gamma^r,
//   r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)),  sigma = 0.07 (f <= fp), 0.09 (f > fp),
//   A_g = 1 - 0.287 ln gamma,
// so that 4 sqrt(integral S df) = Hs to about 1 % for 1 <= gamma <= 7 (A_g corrects the
// Pierson-Moskowitz normalisation for the peak enhancement).
//
// An irregular sea as a sum of N components (the random-phase model, e.g. Goda 2000,
// "Random seas and design of maritime structures", §2.4): the band [f_min, f_max] is cut
// into N equal bins of width df, one component at each bin's centre f_i with the amplitude
// a_i = sqrt(2 S(f_i) df) (deterministic, so the generated spectrum is the target one) and a
// phase phi_i uniform in [0, 2 pi) from std::mt19937_64(seed):
//   eta(t) = sum_i a_i cos(2 pi f_i t + phi_i).
// The amplitudes are then scaled by one factor so that sum a_i^2 / 2 = (Hm0 / 4)^2 exactly:
// the target Hm0 is that of the generated band (the tails outside it and A_g's 1 % are put
// back into it). The sum repeats after 1/df = N / (f_max - f_min) seconds.
#include <cstdint>
#include <vector>

namespace surfsph::sph {

struct JonswapSea {
  double hm0 = 0;            // m, spectral significant height 4 sqrt(m0)
  double tp = 0;             // s, peak period
  double gamma = 3.3;        // peak enhancement (1: Pierson-Moskowitz)
  std::uint64_t seed = 1;    // the phases' generator
  int components = 200;      // N
  double f_min_factor = 0.5; // f_min = f_min_factor / tp
  double f_max_factor = 2.5; // f_max = f_max_factor / tp
};

// S(f), m^2/Hz, DNV-normalised (above); 0 for f <= 0.
double jonswap_density(double f, double hs, double tp, double gamma);

struct WaveComponent {
  double f = 0;          // Hz
  double amplitude = 0;  // m
  double phase = 0;      // rad
};

struct JonswapComponents {
  std::vector<WaveComponent> components;  // increasing f
  double df = 0;       // bin width, Hz
  double scale = 1;    // the amplitudes' factor that makes the band's m0 = (Hm0/4)^2 (>= 1 but for A_g's error)
  double density_scale() const { return scale * scale; }  // the generated spectrum is this times S(f) on the band
};

// The components of `sea` (above). Throws std::invalid_argument for values out of range.
// The phases come from the generator's 53 high bits (u = (r >> 11) 2^-53), so they are the
// same with every standard library.
JonswapComponents jonswap_components(const JonswapSea& sea);

}  // namespace surfsph::sph
