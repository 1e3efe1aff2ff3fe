// Turbulence statistics (SPEC §4): ensemble averaging, TKE and Reynolds stresses, the online
// grid accumulator, Welch spectra, fluxes. Synthetic signals with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "analysis/ensemble.hpp"
#include "analysis/phase_accumulator.hpp"
#include "analysis/spectrum.hpp"
#include "app/scales_command.hpp"
#include "grid/series_file.hpp"
#include "testing.hpp"

using namespace surfsph::analysis;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double T = 2.42;
constexpr int B = 121;

// one sample per block, at the block centres: a block mean is then the sample itself
std::vector<double> block_times(int periods, double t0 = 0) {
  std::vector<double> t;
  for (int j = 0; j < periods * B; ++j) t.push_back(t0 + (j + 0.5) * T / B);
  return t;
}
}  // namespace

// Periodic part plus noise of known variance: the ensemble mean recovers the periodic part
// within 4 sigma/sqrt(N) at every phase; k = 1.4 (s_u^2 + s_w^2)/2 (N-1)/N (the phase mean
// is taken from the same N samples); correlated noise gives tau_ss = -rho r s_u s_w.
TEST(Ensemble, RecoversThePeriodicPartTheNoiseEnergyAndTheStress) {
  const int N = 100;
  const double su = 0.05, sw = 0.03, r = 0.6;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::vector<double> t = block_times(N, 3.0);
  std::vector<double> u, w;
  for (double ti : t) {
    const double a = g(rng), b = g(rng);
    u.push_back(0.4 * std::cos(2 * kPi * (ti - 3.0) / T) + 0.1 * std::cos(4 * kPi * (ti - 3.0) / T) + su * a);
    w.push_back(0.2 * std::sin(2 * kPi * (ti - 3.0) / T) + sw * (r * a + std::sqrt(1 - r * r) * b));
  }
  const PointTurbulence p = point_turbulence(t, u, w, T, 3.0, N);
  ASSERT_EQ(p.bins, B);
  double worst = 0;
  for (int k = 0; k < B; ++k) {
    const double phi = 2 * kPi * p.phase[k];
    worst = std::max(worst, std::abs(p.u_ens[k] - (0.4 * std::cos(phi) + 0.1 * std::cos(2 * phi))) / (su / std::sqrt(N)));
    EXPECT_EQ(p.count[k], N);
  }
  EXPECT_LT(worst, 4.0);
  const double bias = (N - 1.0) / N;
  // the estimates' relative standard error is sqrt(2 / (B N)) = 1.3 %: 4 % is three of them
  EXPECT_NEAR(p.k_mean, 1.4 * 0.5 * (su * su + sw * sw) * bias, 0.04 * 1.4 * 0.5 * (su * su + sw * sw));
  double ss = 0, nx = 0;
  for (int k = 0; k < B; ++k) { ss += p.tau_ss[k] / B; nx += p.tau_nx[k] / B; }
  EXPECT_NEAR(ss, -1000 * r * su * sw * bias, 0.06 * 1000 * r * su * sw);
  EXPECT_LT(ss, 0);  // u' and w' rise together: the shear stress -rho <u'w'> is negative
  EXPECT_NEAR(nx, 1000 * su * su * bias, 0.04 * 1000 * su * su);
}

// Block averaging of a 100 Hz series: blocks of 0.02 s hold two samples; a dry stretch
// leaves NaN blocks that do not count in the phase mean.
TEST(Ensemble, BlockAverageAndDryBlocks) {
  std::vector<double> t, y;
  for (int i = 0; i < 100; ++i) { t.push_back(0.005 + 0.01 * i); y.push_back(i < 50 ? double(i) : std::nan("")); }
  const auto b = block_average(t, y, 0.0, 0.02, 50);
  EXPECT_DOUBLE_EQ(b[0], 0.5);
  EXPECT_DOUBLE_EQ(b[24], 48.5);
  EXPECT_TRUE(std::isnan(b[25]));
  const PhaseMean m = phase_average(b, 25);  // two "periods" of 25 blocks: the second is dry
  EXPECT_EQ(m.count[3], 1);
  EXPECT_DOUBLE_EQ(m.mean[3], 6.5);
}

// The online accumulator, fed grid samples one at a time, equals the offline statistics of
// the same series read back from an HDF5 file, node by node.
TEST(PhaseAccumulatorTest, OnlineEqualsOfflineFromTheStoredSeries) {
  const int N = 12, nodes = 40;
  const std::vector<double> t = block_times(N, 1.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.02);
  const auto file = surfsph::testing::scratch_dir("phase_accumulator") / "grid.h5";
  PhaseAccumulator acc(nodes, B, T, 1.0);
  {
    surfsph::grid::SeriesFile f(file);
    const int su = f.add_series("u", {std::size_t(nodes)}, surfsph::grid::Storage::float64, "m/s");
    const int sw = f.add_series("w", {std::size_t(nodes)}, surfsph::grid::Storage::float64, "m/s");
    const int so = f.add_series("vorticity", {std::size_t(nodes)}, surfsph::grid::Storage::float64, "1/s");
    f.start_appending();
    for (double ti : t) {
      std::vector<double> u(nodes), w(nodes), o(nodes);
      for (int n = 0; n < nodes; ++n) {
        const double ph = 2 * kPi * (ti - 1.0) / T + 0.1 * n;
        // the upper nodes dry out under the troughs
        const bool dry = n > 30 && std::cos(ph) < 0.2 * (n - 30) / 10.0 - 0.1;
        u[n] = dry ? std::nan("") : 0.3 * std::cos(ph) + g(rng);
        w[n] = dry ? std::nan("") : 0.1 * std::sin(ph) + g(rng);
        o[n] = dry ? std::nan("") : 2.0 * std::cos(ph) + 10 * g(rng);
      }
      acc.add(ti, u.data(), w.data(), o.data());
      f.append(su, u.data());
      f.append(sw, w.data());
      f.append(so, o.data());
    }
  }
  const surfsph::grid::SeriesReader r(file);
  const auto U = r.read("u").values, W = r.read("w").values;
  const EnsembleOptions opt;
  const PhaseAccumulator::Fields f7 = acc.fields(7, opt), mean = acc.fields(-1, opt);
  int compared = 0;
  for (int n = 0; n < nodes; ++n) {
    std::vector<double> un, wn;
    for (std::size_t i = 0; i < t.size(); ++i) { un.push_back(U[i * nodes + n]); wn.push_back(W[i * nodes + n]); }
    const PointTurbulence p = point_turbulence(t, un, wn, T, 1.0, N, opt);
    EXPECT_EQ(f7.count[n], p.count[7]) << n;
    if (p.count[7] == 0) {
      EXPECT_TRUE(std::isnan(f7.u_ens[n]));
      continue;
    }
    EXPECT_NEAR(f7.u_ens[n], p.u_ens[7], 1e-12) << n;
    EXPECT_NEAR(f7.k[n], p.k[7], 1e-12) << n;
    EXPECT_NEAR(f7.tau_ss[n], p.tau_ss[7], 1e-9) << n;
    EXPECT_NEAR(f7.tau_nz[n], p.tau_nz[7], 1e-9) << n;
    EXPECT_NEAR(mean.k[n], p.k_mean, 1e-12) << n;
    ++compared;
  }
  EXPECT_GT(compared, 30);
  EXPECT_EQ(acc.samples(), t.size());
}

// A -5/3 spectrum: the fitted slope is within 0.1 of it; Parseval holds for white noise.
TEST(Spectrum, FindsTheSlopeAndKeepsTheVariance) {
  const double fs = 50.0;  // 0.02 s blocks: Nyquist at 25 Hz (SPEC §4)
  const int n = 1 << 13;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> phase(0, 2 * kPi);
  std::vector<double> y(n, 0.0);
  // a sum of cosines on the FFT grid of the whole record, amplitude^2 ~ f^(-5/3)
  for (int m = 1; m < n / 2; ++m) {
    const double f = m * fs / n, a = std::pow(f, -5.0 / 6.0), ph = phase(rng);
    for (int i = 0; i < n; ++i) y[i] += a * std::cos(2 * kPi * m * i / double(n) + ph);
  }
  const Spectrum s = welch_psd(y, fs, 512);
  EXPECT_EQ(s.segments, 2 * n / 512 - 1);
  const SlopeFit fit = loglog_slope(s, 0.5, 10.0);
  EXPECT_NEAR(fit.slope, -5.0 / 3.0, 0.1) << fit.points;
  EXPECT_GT(fit.points, 90);  // 0.098 Hz bins

  std::normal_distribution<double> g(0.0, 0.7);
  std::vector<double> noise(20000);
  for (double& v : noise) v = g(rng);
  const Spectrum sn = welch_psd(noise, fs, 512);
  EXPECT_NEAR(sn.variance(), 0.49, 0.49 * 0.03);  // Parseval, within the estimate's scatter
  EXPECT_NEAR(loglog_slope(sn, 1.0, 24.0).slope, 0.0, 0.1);
}

// A flow that carries nothing on average (an oscillation, all wet) gives zero flux; a
// uniform current U over a depth gives exactly U times the depth.
TEST(Flux, ZeroForOscillationExactForUniformCurrent) {
  const std::size_t samples = B * 4, nodes = 20;
  const double dz = 0.01;
  std::vector<double> osc(samples * nodes), cur(samples * nodes, 0.25), ens(B * nodes);
  for (std::size_t i = 0; i < samples; ++i)
    for (std::size_t k = 0; k < nodes; ++k) osc[i * nodes + k] = 0.3 * std::cos(2 * kPi * (i + 0.5) / B);
  for (int b = 0; b < B; ++b)
    for (std::size_t k = 0; k < nodes; ++k) ens[b * nodes + k] = 0.3 * std::cos(2 * kPi * (b + 0.5) / B);
  EXPECT_NEAR(profile_mean(osc, samples, nodes, dz).flux, 0.0, 1e-14);
  EXPECT_NEAR(normalised_flux(ens, B, nodes), 0.0, 1e-12);
  const ProfileMean c = profile_mean(cur, samples, nodes, dz);
  EXPECT_DOUBLE_EQ(c.flux, 0.25 * nodes * dz);
  EXPECT_DOUBLE_EQ(c.u_mean_wet[3], 0.25);
  // the same current wet half of the time at the top node: the flux counts it half
  for (std::size_t i = 0; i < samples; i += 2) cur[i * nodes + nodes - 1] = std::nan("");
  const ProfileMean h = profile_mean(cur, samples, nodes, dz);
  EXPECT_DOUBLE_EQ(h.wet_fraction[nodes - 1], 0.5);
  EXPECT_DOUBLE_EQ(h.u_mean_wet[nodes - 1], 0.25);
  EXPECT_NEAR(h.flux, 0.25 * (nodes - 0.5) * dz, 1e-15);
}

// The length scales at G8, G10 (incipient breaking, C = 0.04), G21 and G23 (inner surf
// zone, C = 0.18) of the SF05 case, against values worked by hand from SPEC §1 and §4:
// d = 0.34 - (x - 1.904)/20, lambda0 = C d, z_cr - z_b = C d / 0.4, l = 6 lambda0.
TEST(Scales, SF05GaugesAgainstHandValues) {
  surfsph::app::ScalesRequest rq;
  rq.case_file = surfsph::testing::source_path("cases/sf05.toml");
  const auto r = surfsph::app::scales_command(rq);
  struct Hand { const char* gauge; double d, C, lambda0, z_cr, l; bool resolved; double dx; };
  const Hand hand[] = {
      {"G8", 0.1582, 0.04, 6.328e-3, 15.82e-3, 37.97e-3, false, 0.006},
      {"G10", 0.14835, 0.04, 5.934e-3, 14.835e-3, 35.60e-3, false, 0.005},
      {"G21", 0.0954, 0.18, 17.172e-3, 42.93e-3, 103.03e-3, true, 0.015},
      {"G23", 0.0752, 0.18, 13.536e-3, 33.84e-3, 81.22e-3, true, 0.010},
  };
  for (const Hand& h : hand) {
    const surfsph::app::GaugeScales* s = nullptr;
    for (const auto& g : r.gauges)
      if (g.gauge == h.gauge) s = &g;
    ASSERT_NE(s, nullptr) << h.gauge;
    EXPECT_NEAR(s->d_m, h.d, 1e-9) << h.gauge;
    EXPECT_DOUBLE_EQ(s->c_lambda, h.C) << h.gauge;
    EXPECT_NEAR(s->lambda0_m, h.lambda0, 2e-6) << h.gauge;
    EXPECT_NEAR(s->z_cr_above_bed_m, h.z_cr, 5e-6) << h.gauge;
    EXPECT_NEAR(s->l_upper_m, h.l, 2e-5) << h.gauge;
    EXPECT_NEAR(s->l_ei_m, h.lambda0 / 6, 1e-6) << h.gauge;
    EXPECT_EQ(s->resolved, h.resolved) << h.gauge;  // the case's dx is 10 mm
    EXPECT_DOUBLE_EQ(s->dx_needed_m, h.dx) << h.gauge;
    EXPECT_GT(s->particles, 0) << h.gauge;
  }
}

// `surfsph turbulence` end to end, on a gauge file written with known signals (the SF05
// case beside it for the period and the warm-up): 100 Hz samples of
//   eta = d + 0.05 cos, U = 0.3 cos, Q = 0.002 + 0.05 cos (m^2/s),
//   u = 0.3 cos + 0.04 noise, w = 0.1 sin + 0.03 noise at every node (all below eta).
// The 0.02 s blocks average two samples, so the noise's block variance is half its own.
TEST(TurbulenceCommand, SyntheticGaugeFileEndToEnd) {
  namespace fs = std::filesystem;
  const fs::path run = surfsph::testing::scratch_dir("turbulence_e2e");
  fs::copy_file(surfsph::testing::source_path("cases/sf05.toml"), run / "case.toml");
  const double d = 0.34, q0 = 0.002, A = 0.05, su = 0.04, sw = 0.03, x = 1.094, fs_hz = 100;
  const int periods = 30, K = 15;  // z = 0 ... 0.28 m
  const int samples = int(periods * T * fs_hz);
  {
    surfsph::grid::SeriesFile f(run / "gauges.h5");
    using surfsph::grid::Storage;
    const std::string g = "gauges/G1";
    std::vector<double> z(K);
    for (int k = 0; k < K; ++k) z[k] = 0.02 * k;
    f.add_array(g + "/z", {std::size_t(K)}, z, "m");
    f.set_attribute(g, "x_m", x);
    f.set_attribute(g, "z_bed_m", 0.0);
    const int t_id = f.add_series("t", {}, Storage::float64, "s");
    const int eta_id = f.add_series(g + "/eta_kernel", {}, Storage::float64, "m");
    const int U_id = f.add_series(g + "/U", {}, Storage::float64, "m/s");
    const int Q_id = f.add_series(g + "/Q", {}, Storage::float64, "m^2/s");
    const int u_id = f.add_series(g + "/u", {std::size_t(K)}, Storage::float64, "m/s");
    const int w_id = f.add_series(g + "/w", {std::size_t(K)}, Storage::float64, "m/s");
    f.start_appending();
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::vector<double> u(K), w(K);
    for (int i = 0; i < samples; ++i) {
      // off the block edges (t_start + j 0.02 s), as a run's samples are: each block holds two
      const double t = (i + 0.3) / fs_hz, c = std::cos(2 * kPi * t / T), s = std::sin(2 * kPi * t / T);
      const double eta = d + 0.05 * c, U = 0.3 * c, Q = q0 + A * c;
      for (int k = 0; k < K; ++k) { u[k] = 0.3 * c + su * n01(rng); w[k] = 0.1 * s + sw * n01(rng); }
      f.append(t_id, &t);
      f.append(eta_id, &eta);
      f.append(U_id, &U);
      f.append(Q_id, &Q);
      f.append(u_id, u.data());
      f.append(w_id, w.data());
    }
  }
  const auto r = surfsph::testing::run_surfsph("turbulence " + run.string() + " --band 1,8");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(run / "turbulence" / "turbulence.json");
  ASSERT_TRUE(in) << r.output;
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["gauges"].size(), 1u);
  const auto& g = j["gauges"][0];
  const int N = g["periods"];
  EXPECT_GE(N, periods - 6);  // the warm-up and the travel time to G1 take a few
  EXPECT_NEAR(double(g["z_swl_m"]), 0.28, 1e-12);
  // the mean flux is q0, exactly: whole periods of blocks average the cosine out
  EXPECT_NEAR(double(g["flux_m2_per_s"]), q0, 1e-9);
  // |sum Q_ens| / sum |Q_ens| over the period: q0 / mean |q0 + A cos|
  double mean_abs = 0;
  for (int b = 0; b < 1000; ++b) mean_abs += std::abs(q0 + A * std::cos(2 * kPi * (b + 0.5) / 1000)) / 1000;
  EXPECT_NEAR(double(g["normalised_flux"]), q0 / mean_abs, 0.01 * q0 / mean_abs);
  // the column's u has no mean: its flux is the noise's, sigma / sqrt(blocks) per node
  EXPECT_NEAR(double(g["flux_column_m2_per_s"]), 0.0, 4 * su / std::sqrt(2.0 * B * N) * 0.02 * K);
  // k at the still-water node: 1.4 (s_u^2 + s_w^2) / 2, halved by the two-sample blocks,
  // times (N-1)/N; its relative standard error is about sqrt(2 / (B N)) = 2.5 %
  const double k_expected = 1.4 * 0.5 * (su * su + sw * sw) / 2 * (N - 1.0) / N;
  EXPECT_NEAR(double(g["k_swl_m2_per_s2"]), k_expected, 0.08 * k_expected);
  EXPECT_NEAR(double(g["eta_ens_rms_m"]), 0.05 / std::sqrt(2.0), 0.005 * 0.05);
  EXPECT_NEAR(double(g["U_ens_rms_m_per_s"]), 0.3 / std::sqrt(2.0), 0.005 * 0.3);
  // white noise: a flat spectrum
  EXPECT_NEAR(double(g["slope_u"]), 0.0, 0.3);
  EXPECT_NEAR(double(g["slope_w"]), 0.0, 0.3);
  for (const char* file : {"G1_phase.csv", "G1_profile.csv", "G1_spectrum.csv", "turbulence.csv"})
    EXPECT_TRUE(fs::exists(run / "turbulence" / file)) << file;
  // a gauge the file does not hold is an input error
  EXPECT_EQ(surfsph::testing::run_surfsph("turbulence " + run.string() + " --gauges G9").code, 2);
}
