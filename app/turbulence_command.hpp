#pragma once
// `surfsph turbulence RUN`: ensemble statistics at the gauges of a run (SPEC §4,
// analysis/ensemble.hpp, analysis/spectrum.hpp), from RUN/gauges.h5 and RUN/case.toml.
//
// A column node is in the water while it is below the free surface (the kernel-sum level
// eta_kernel); above it the gauge's u and w do not count.
// Per gauge, over N whole periods after its warm-up (as `waves`: the warm-up plus the
// travel time from the paddle, in whole periods):
//   - eta_ens and U_ens (phase averages), their rms over the period;
//   - at every column node: u_ens, w_ens, <u'^2>, <w'^2>, <u'w'>, k_ens (transverse factor
//     f), tau_nx, tau_nz, tau_ss per phase bin; the period means give the profiles;
//   - u_mean(z) (dry counted as 0) and over wet samples only (the undertow and drift
//     profile);
//   - the volume flux: the period mean of the gauge's particle flux Q (coupling/gauges.hpp)
//     and its normalised form |∫ Q_ens| / ∫ |Q_ens| over the period (SPEC §4: below 5 %).
//     The same two from the column (sum u_mean dz, and |∫∫ u_ens| / ∫∫ |u_ens|) are kept
//     as flux_column and normalised_flux_column; they are biased at steep bore faces
//     (see Q). Files written before Q existed get the column figures in both.
//   - Welch spectra of u' and w' at the node nearest the still-water level (the 0.02 s blocks:
//     Nyquist 25 Hz), with log-log slopes fitted over [f_lo, f_hi] to set against -5/3 and -3.
// Writes into OUT (default RUN/turbulence): turbulence.csv and turbulence.json (one row per
// gauge), and per gauge G_phase.csv (at the still-water node), G_profile.csv, G_spectrum.csv.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/ensemble.hpp"

namespace surfsph::app {

struct TurbulenceRequest {
  std::filesystem::path run;
  double warmup_periods = 2;
  std::optional<double> period;       // s; default the case's wavemaker period
  int periods = 0;                    // N; 0: every whole period after the warm-up
  std::vector<std::string> gauges;    // empty: all
  analysis::EnsembleOptions ensemble; // bins per period, transverse factor (rho: the case's rho0)
  int segment = 256;                  // Welch segment, blocks (5.1 s at 0.02 s)
  double f_lo = 1.0, f_hi = 8.0;      // slope-fit band, Hz
  std::filesystem::path out;          // "" : RUN/turbulence
};

struct GaugeTurbulence {
  std::string gauge;
  double x_m = 0, d_m = 0, t_start_s = 0;
  int periods = 0;
  double z_swl_m = 0;                  // the column node used as the still-water level
  double k_swl = 0;                    // period-mean k_ens there, m^2/s^2
  double k_max_column = 0;             // largest period-mean k_ens in the column
  double eta_rms_m = 0, U_rms_m_s = 0; // rms of eta_ens and U_ens over the period
  double U_mean_m_s = 0;               // period mean of U_ens
  double flux_m2_s = 0, normalised_flux = 0;                // from Q
  double flux_column_m2_s = 0, normalised_flux_column = 0;  // from the column's u
  double slope_u = 0, slope_w = 0;     // spectra at the still-water node
};

struct TurbulenceReport {
  std::vector<std::filesystem::path> files;
  std::vector<GaugeTurbulence> gauges;  // sorted by x
  double period_s = 0;
  std::string summary;
  std::vector<std::string> notes;
};

TurbulenceReport turbulence_command(const TurbulenceRequest& request);

}  // namespace surfsph::app
