// Irregular waves: the JONSWAP spectrum and its components (sph/jonswap_spectrum.hpp), the
// piston signal built from them (sph/piston_wavemaker.hpp), and the spectral statistics
// of a series generated from a known spectrum (analysis/irregular.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/irregular.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/waves.hpp"
#include "cases/case_config.hpp"
#include "sph/jonswap_spectrum.hpp"
#include "sph/piston_wavemaker.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {

constexpr double pi = std::numbers::pi;

// trapezoidal integral of f^n S(f) over [a, b]
double moment(int n, double hs, double tp, double gamma, double a, double b) {
  const int steps = 200000;
  const double h = (b - a) / steps;
  double s = 0;
  for (int i = 0; i <= steps; ++i) {
    const double f = a + i * h;
    s += (i == 0 || i == steps ? 0.5 : 1.0) * std::pow(f, n) * sph::jonswap_density(f, hs, tp, gamma);
  }
  return s * h;
}

std::vector<double> series(const std::vector<sph::WaveComponent>& c, double fs, double duration) {
  std::vector<double> eta(std::size_t(duration * fs), 0.0);
  for (const auto& w : c)
    for (std::size_t j = 0; j < eta.size(); ++j) eta[j] += w.amplitude * std::cos(2 * pi * w.f * (j / fs) + w.phase);
  return eta;
}

}  // namespace

TEST(Jonswap, DnvNormalisationAndPeak) {
  // 4 sqrt(m0) = Hs within DNV's stated accuracy (about 1 %) for gamma 1 to 7, and the
  // density peaks at fp
  for (double gamma : {1.0, 3.3, 7.0}) {
    const double m0 = moment(0, 0.1, 2.0, gamma, 0.01, 20.0);
    EXPECT_NEAR(4 * std::sqrt(m0) / 0.1, 1.0, 0.015) << gamma;
  }
  const double fp = 0.5;
  EXPECT_GT(sph::jonswap_density(fp, 0.1, 2.0, 3.3), sph::jonswap_density(fp * 0.98, 0.1, 2.0, 3.3));
  EXPECT_GT(sph::jonswap_density(fp, 0.1, 2.0, 3.3), sph::jonswap_density(fp * 1.02, 0.1, 2.0, 3.3));
  // gamma = 1 is Pierson-Moskowitz: (5/16) Hs^2 fp^4 f^-5 exp(-1.25 (f/fp)^-4)
  const double f = 0.7;
  EXPECT_NEAR(sph::jonswap_density(f, 0.1, 2.0, 1.0), 5.0 / 16 * 0.01 * std::pow(fp, 4) * std::pow(f, -5) * std::exp(-1.25 * std::pow(f / fp, -4)),
              1e-15);
}

TEST(Jonswap, ComponentsCarryTheTargetEnergyWithReproduciblePhases) {
  sph::JonswapSea sea;
  sea.hm0 = 0.1;
  sea.tp = 2.2;
  sea.components = 150;
  sea.seed = 42;
  const auto a = sph::jonswap_components(sea), b = sph::jonswap_components(sea);
  ASSERT_EQ(a.components.size(), 150u);
  double m0 = 0;
  for (std::size_t i = 0; i < a.components.size(); ++i) {
    m0 += 0.5 * a.components[i].amplitude * a.components[i].amplitude;
    EXPECT_EQ(a.components[i].phase, b.components[i].phase);
    EXPECT_GE(a.components[i].phase, 0.0);
    EXPECT_LT(a.components[i].phase, 2 * pi);
  }
  EXPECT_NEAR(4 * std::sqrt(m0), 0.1, 1e-12);
  EXPECT_NEAR(a.df, 2.0 / 2.2 / 150, 1e-15);
  EXPECT_NEAR(a.components.front().f, 0.5 / 2.2 + a.df / 2, 1e-15);
  // the scale puts back what lies outside [0.5, 2.5] fp: a few per cent
  const double band = moment(0, 0.1, 2.2, 3.3, 0.5 / 2.2, 2.5 / 2.2), all = moment(0, 0.1, 2.2, 3.3, 0.01, 20.0);
  EXPECT_NEAR(a.density_scale(), (0.1 / 4) * (0.1 / 4) / band, 1e-3 * a.density_scale());
  EXPECT_GT(a.density_scale(), all / band * 0.98);
  sea.seed = 43;
  EXPECT_NE(sph::jonswap_components(sea).components[0].phase, a.components[0].phase);
}

TEST(Jonswap, PistonSignalFromTheTransferFunction) {
  // each component's stroke amplitude is its wave amplitude over H/S at its own kd; U = dX/dt;
  // the excursion bound is the sum of the amplitudes
  sph::JonswapSea sea;
  sea.hm0 = 0.1;
  sea.tp = 2.2;
  sea.components = 80;
  const double d = 0.34, g = 9.81;
  const auto comps = sph::jonswap_components(sea);
  const sph::PistonMotion m = sph::PistonMotion::make_jonswap(sea, d, g, 2.0);
  ASSERT_EQ(m.components.size(), comps.components.size());
  double sum = 0;
  for (std::size_t i = 0; i < comps.components.size(); ++i) {
    const auto& w = comps.components[i];
    const double kd = sph::wavenumber(1 / w.f, d, g) * d;
    EXPECT_NEAR(m.components[i].amplitude, w.amplitude / sph::piston_transfer(kd), 1e-15);
    EXPECT_NEAR(m.components[i].omega, 2 * pi * w.f, 1e-12);
    EXPECT_EQ(m.components[i].phase, w.phase);
    sum += m.components[i].amplitude;
  }
  EXPECT_NEAR(m.max_excursion(), sum, 1e-15);
  EXPECT_NEAR(m.t_ramp, 4.4, 1e-12);
  EXPECT_EQ(m.position(0.0), 0.0);
  double peak = 0;
  for (double t = 0.05; t < 60.0; t += 0.0731) {
    const double e = 1e-6, fd = (m.position(t + e) - m.position(t - e)) / (2 * e);
    EXPECT_NEAR(m.velocity(t), fd, 1e-7) << t;
    peak = std::max(peak, std::abs(m.position(t)));
  }
  EXPECT_LE(peak, m.max_excursion());
  // after the ramp, the position is the plain sum
  double x = 0;
  for (const auto& c : m.components) x += c.amplitude * std::sin(c.omega * 20.0 + c.phase);
  EXPECT_NEAR(m.position(20.0), x, 1e-14);
}

TEST(Irregular, HmoAndPeakPeriodOfASeriesFromAKnownSpectrum) {
  // a JONSWAP series (Hm0 = 0.1 m, Tp = 2.2 s, gamma 3.3, 1000 components) over its whole
  // repeat period 1/df = 500 Tp at 20 Hz, long enough for Welch's estimate (segments of
  // 16 Tp, 61 of them) to settle: Hm0, the peak of the 3-bin smoothed spectrum, T_m01
  const double fs = 20, tm01 = moment(0, 0.1, 2.2, 3.3, 0.5 / 2.2, 2.5 / 2.2) / moment(1, 0.1, 2.2, 3.3, 0.5 / 2.2, 2.5 / 2.2);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    sph::JonswapSea sea;
    sea.hm0 = 0.1;
    sea.tp = 2.2;
    sea.components = 1000;
    sea.seed = seed;
    const auto jc = sph::jonswap_components(sea);
    const std::vector<double> eta = series(jc.components, fs, 1 / jc.df);
    const int segment = 2 * int(std::lround(16 * sea.tp * fs / 2));
    const analysis::Spectrum s = analysis::welch_psd(eta, fs, segment);
    const analysis::IrregularStats st = analysis::irregular_stats(s, 0.4 / sea.tp, 3.0 / sea.tp);
    EXPECT_NEAR(st.Hm0 / sea.hm0, 1.0, 0.02) << seed;
    EXPECT_NEAR(st.Tp / sea.tp, 1.0, 0.03) << seed;
    EXPECT_NEAR(st.Tm01 / tm01, 1.0, 0.02) << seed;
    // H_1/3 from zero up-crossing: 0.9-1.0 Hm0 (Goda 2000: about 0.95 for usual spectral widths)
    std::vector<double> t(eta.size());
    for (std::size_t j = 0; j < t.size(); ++j) t[j] = j / fs;
    const double h13 = analysis::significant_height(analysis::zero_upcrossing(t, eta, 0.0, {1, 0.2}));
    EXPECT_NEAR(h13 / sea.hm0, 0.95, 0.05) << seed;
  }
}

TEST(Irregular, SixtyPeakPeriodsAsTheFlumeRecords) {
  // 60 Tp at 100 Hz, as `surfsph waves` reads a run (Welch segments of 16 Tp, six of them):
  // shorter than the repeat period, so the record holds the target's energy only up to
  // chance; over five seeds Hm0 comes within 6 % of the target and Tp within 5 % (why the
  // flume's gauges are also compared with the linear sea at the same x over the same window)
  const double fs = 100;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    sph::JonswapSea sea;
    sea.hm0 = 0.1;
    sea.tp = 2.42;
    sea.seed = seed;
    const std::vector<double> eta = series(sph::jonswap_components(sea).components, fs, 60 * sea.tp);
    const analysis::Spectrum s = analysis::welch_psd(eta, fs, 2 * int(std::lround(16 * sea.tp * fs / 2)));
    const analysis::IrregularStats st = analysis::irregular_stats(s, 0.5 / sea.tp, 2.5 / sea.tp);
    EXPECT_NEAR(st.Hm0 / sea.hm0, 1.0, 0.06) << seed;
    EXPECT_NEAR(st.Tp / sea.tp, 1.0, 0.05) << seed;
  }
}

TEST(Irregular, MomentsPeakAndResampling) {
  // a flat spectrum on 0.1 Hz bins: moments by hand, the peak of a single bump by its parabola
  analysis::Spectrum s;
  s.df = 0.1;
  for (int m = 0; m <= 20; ++m) s.f.push_back(m * 0.1), s.psd.push_back(1.0);
  const auto mo = analysis::spectral_moments(s, 0.5, 1.0);
  EXPECT_EQ(mo.bins, 6);
  EXPECT_NEAR(mo.m0, 0.6, 1e-12);
  EXPECT_NEAR(mo.m1, 0.1 * (0.5 + 0.6 + 0.7 + 0.8 + 0.9 + 1.0), 1e-12);
  for (int m = 0; m <= 20; ++m) s.psd[m] = std::exp(-std::pow((s.f[m] - 0.83) / 0.2, 2));
  EXPECT_NEAR(analysis::peak_frequency(s, 0.1, 2.0, 1), 0.83, 0.01);
  // resampling: a line is exact, NaN stays next to where it was
  const std::vector<double> t{0.0, 0.011, 0.02, 0.0305, 0.04}, y{0.0, 0.011, 0.02, 0.0305, 0.04};
  const auto r = analysis::resample_uniform(t, y, 0.0, 0.04, 0.01);
  ASSERT_EQ(r.size(), 5u);
  for (std::size_t j = 0; j < r.size(); ++j) EXPECT_NEAR(r[j], 0.01 * j, 1e-15);
  const auto rn = analysis::resample_uniform(t, {0.0, NAN, 0.02, 0.03, 0.04}, 0.0, 0.04, 0.01);
  EXPECT_TRUE(std::isnan(rn[1]));
  EXPECT_FALSE(std::isnan(rn[3]));
}

// ---- the case keys ----

TEST(JonswapCase, Sf05JonswapResolves) {
  const cases::CaseConfig c = surfsph::testing::load_project_case("sf05_jonswap.toml");
  const cases::WavemakerConfig& w = c.wavemaker;
  ASSERT_TRUE(w.enabled);
  EXPECT_EQ(w.spectrum, cases::WaveSpectrum::jonswap);
  EXPECT_EQ(w.sea.hm0, 0.10);
  EXPECT_EQ(w.sea.tp, 2.42);
  EXPECT_EQ(w.sea.gamma, 3.3);
  EXPECT_EQ(w.sea.components, 200);
  EXPECT_EQ(w.period, 2.42);  // warm-ups and the ramp count in peak periods
  EXPECT_EQ(w.height, 0.10);
  EXPECT_FALSE(w.second_order);
  const sph::PistonMotion m = cases::paddle_motion(w, c.solver.g);
  EXPECT_EQ(m.components.size(), 200u);
  EXPECT_NEAR(c.geometry.paddle_reach, m.max_excursion(), 1e-15);
  // the regular case stays a two-harmonic paddle
  const cases::CaseConfig r = surfsph::testing::load_project_case("sf05.toml");
  EXPECT_EQ(r.wavemaker.spectrum, cases::WaveSpectrum::regular);
  EXPECT_TRUE(cases::paddle_motion(r.wavemaker, r.solver.g).harmonics);
}

TEST(JonswapCase, BadKeysNameThemselves) {
  const auto file = surfsph::testing::source_path("cases/sf05_jonswap.toml");
  const auto fails = [&](const std::vector<std::string>& set, const std::string& key, const std::string& reason) {
    try {
      cases::load_case(file, set);
      ADD_FAILURE() << "accepted: " << set.front();
    } catch (const cases::CaseError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'wavemaker." + key + "'"), std::string::npos) << m;
      EXPECT_NE(m.find(reason), std::string::npos) << m;
    }
  };
  fails({"wavemaker.gamma=0.5"}, "gamma", "must be in [1, 20]");
  fails({"wavemaker.components=0"}, "components", "must be in [1, 10000]");
  fails({"wavemaker.components=2.5"}, "components", "must be an integer");
  fails({"wavemaker.f_min=1.2"}, "f_min", "must be in [0.05, 1)");
  fails({"wavemaker.f_max=1.0"}, "f_max", "must be > 1");
  fails({"wavemaker.hm0=0.2"}, "hm0", "would break at the paddle");
  fails({"wavemaker.hm0=-1"}, "hm0", "must be > 0");
  fails({"wavemaker.seed=-3"}, "seed", "must be in [0,");
  fails({"wavemaker.spectrum=\"pm\""}, "spectrum", "must be one of \"regular\", \"jonswap\"");
  fails({"wavemaker.period=2.0"}, "period", "a JONSWAP sea takes hm0 and tp");
  fails({"wavemaker.second_order=true"}, "second_order", "for regular waves");
  // and the sea's keys on a regular wavemaker
  try {
    cases::load_case(surfsph::testing::source_path("cases/sf05.toml"), {"wavemaker.hm0=0.1"});
    ADD_FAILURE() << "hm0 accepted on regular waves";
  } catch (const cases::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("'wavemaker.hm0': is a key of an irregular sea"), std::string::npos) << e.what();
  }
}
