#pragma once
// Ensemble (phase) averaging and turbulence statistics of periodic flows (SPEC §4, after
// Nadaoka et al. 1989).
//
// A series y(t) (a velocity at one point) is first averaged over time blocks of T/B
// (B = 121 blocks per period by default: 0.02 s at T = 2.42 s); block j covers
// [t_start + j T/B, t_start + (j + 1) T/B) and its value is the mean of the finite samples
// inside it (NaN when there are none: a dry point). Then, over N periods after t_start,
//   y_ens(k) = (1/n_k) sum_i y_b(k + i B),       y'(j) = y_b(j) - y_ens(j mod B),
// with n_k the number of finite blocks at phase k (each phase keeps its own count). From u and
// w at one point:
//   <u'^2>(k), <w'^2>(k), <u'w'>(k) = phase means of u'^2, w'^2, u'w',
//   k_ens = f (<u'^2> + <w'^2>)/2 (f = 1.4 stands for the missing transverse component),
//   tau_nx = rho <u'^2>, tau_nz = rho <w'^2>, tau_ss = -rho <u'w'>.
// The same statistics from sums (n, sum y, sum y^2, sum y z) are what the online grid
// accumulator keeps (phase_accumulator.hpp): <y'^2> = sum y^2 / n - (sum y / n)^2.
#include <cstddef>
#include <vector>

namespace surfsph::analysis {

struct EnsembleOptions {
  int blocks_per_period = 121;
  double transverse_factor = 1.4;  // 2-D TKE: k = f (<u'^2> + <w'^2>) / 2
  double rho = 1000;               // for the stresses, kg/m^3
};

// The phase bin (0 .. bins-1) of time t, counted from t_start with period T.
int phase_bin(double t, double t_start, double period, int bins);

// Block means of (t, y) over n_blocks blocks of length dt_block from t0 (NaN: an empty block).
std::vector<double> block_average(const std::vector<double>& t, const std::vector<double>& y, double t0, double dt_block,
                                  std::size_t n_blocks);

// Per phase bin: the ensemble mean and the count of finite blocks that made it.
struct PhaseMean {
  std::vector<double> mean;
  std::vector<int> count;
};
PhaseMean phase_average(const std::vector<double>& blocks, int bins);

// y_b - y_ens at every block (NaN where y_b is NaN).
std::vector<double> fluctuation(const std::vector<double>& blocks, const PhaseMean& ens);

// The turbulence statistics at one point over one period of phase bins.
struct PointTurbulence {
  int bins = 0, periods = 0;
  double period = 0, t_start = 0;
  std::vector<double> phase;  // bin centres as a fraction of the period
  std::vector<double> u_ens, w_ens, uu, ww, uw, k, tau_nx, tau_nz, tau_ss;
  std::vector<int> count;         // finite blocks per bin (both u and w)
  std::vector<double> u_fluct, w_fluct;  // u', w' per block over the N periods
  double k_mean = 0;              // k_ens averaged over the bins that have samples
  double u_mean = 0, u_rms = 0;   // period mean of u_ens, rms of u_ens - mean
};

// u, w sampled at t; N = `periods` whole periods from t_start. Throws std::invalid_argument
// for mismatched lengths or a window beyond the series.
PointTurbulence point_turbulence(const std::vector<double>& t, const std::vector<double>& u, const std::vector<double>& w,
                                 double period, double t_start, int periods, const EnsembleOptions& opt = {});

// Flux of a period-mean velocity profile: sum over nodes of u_mean dz, with u_mean the time
// mean of u counting dry samples as zero (the Eulerian volume flux below the moving surface).
// `u` holds samples x nodes (row-major), NaN where dry.
struct ProfileMean {
  std::vector<double> u_mean;      // per node, dry counted as 0 (what carries the flux)
  std::vector<double> u_mean_wet;  // per node, over wet samples only (the undertow / drift profile)
  std::vector<double> wet_fraction;
  double flux = 0;                 // sum u_mean dz, m^2/s
};
ProfileMean profile_mean(const std::vector<double>& u, std::size_t samples, std::size_t nodes, double dz);

// |∫∫ u_ens dz dt| / ∫∫ |u_ens| dz dt over one period of the phase-averaged profile
// (bins x nodes, NaN where dry): 0 for a flow that carries nothing on average.
double normalised_flux(const std::vector<double>& u_ens, int bins, std::size_t nodes);

}  // namespace surfsph::analysis
