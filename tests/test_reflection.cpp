// Incident and reflected waves separated from synthetic gauge records on a flat bed
// (analysis/reflection.hpp): a known incident + reflected pair, regular and irregular
// (JONSWAP), with noise, through two gauges (Goda & Suzuki) and three (Mansard & Funke).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "analysis/reflection.hpp"
#include "app/waves_command.hpp"
#include "grid/series_file.hpp"
#include "sph/jonswap_spectrum.hpp"
#include "sph/piston_wavemaker.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {

constexpr double g = 9.81, d = 0.34, pi = std::numbers::pi;

double k_of(double f) { return sph::wavenumber(1.0 / f, d, g); }

// eta at x of incident components (a, f, phi) running in +x and their reflection Kr a
// running in -x with the phase of a reflector at x_w (-2 k x_w) plus psi, and white noise.
struct Synthetic {
  std::vector<double> t;
  std::vector<std::vector<double>> eta;
};
Synthetic synthesise(const std::vector<double>& x, const std::vector<sph::WaveComponent>& incident, double Kr, double x_w, double psi,
                     double fs, double duration, double noise, std::uint64_t seed) {
  Synthetic s;
  const std::size_t n = std::size_t(duration * fs);
  for (std::size_t j = 0; j < n; ++j) s.t.push_back(j / fs);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> white(0.0, noise);
  for (double xp : x) {
    std::vector<double> e(n, 0.0);
    for (const sph::WaveComponent& c : incident) {
      const double w = 2 * pi * c.f, k = k_of(c.f);
      for (std::size_t j = 0; j < n; ++j) {
        e[j] += c.amplitude * std::cos(w * s.t[j] - k * xp + c.phase);
        e[j] += Kr * c.amplitude * std::cos(w * s.t[j] + k * xp + c.phase - 2 * k * x_w + psi);
      }
    }
    for (double& v : e) v += white(rng);
    s.eta.push_back(std::move(e));
  }
  return s;
}

}  // namespace

TEST(Reflection, ConditioningIsGodaAndSuzukisBandForTwoGauges) {
  // D = sin^2 k dx for two gauges; Goda & Suzuki's limits dx/L = 0.05 and 0.45 sit on the bound
  const double dx = 0.42;
  for (double ratio : {0.05, 0.45}) {
    const double k = 2 * pi * ratio / dx;
    EXPECT_NEAR(analysis::reflection_conditioning({1.0, 1.0 + dx}, k), analysis::reflection_min_conditioning(), 1e-12);
  }
  EXPECT_NEAR(analysis::reflection_conditioning({1.0, 1.0 + dx}, 2 * pi * 0.25 / dx), 1.0, 1e-12);
  EXPECT_NEAR(analysis::reflection_conditioning({1.0, 1.0 + dx}, 2 * pi * 0.5 / dx), 0.0, 1e-12);
  // Mansard & Funke's spacing at L: x12 = L/10, x13 = L/4 is well conditioned
  const double L = 4.247, k = 2 * pi / L;
  EXPECT_GT(analysis::reflection_conditioning({0.7, 0.7 + L / 10, 0.7 + L / 4}, k), 0.2);
}

TEST(Reflection, RegularWaveIncidentAndReflectedHeightsWithNoise) {
  // SF05's wave (T = 2.42 s, H = 0.105 m) with Kr = 0.2 off a reflector at x = 7 m, noise of
  // 4 % of the incident amplitude, 40 s at 100 Hz
  const double T = 2.42, f = 1 / T, H = 0.105, Kr = 0.2;
  const std::vector<sph::WaveComponent> wave{{f, H / 2, 0.7}};
  const std::vector<double> three{0.70, 1.12, 1.75}, two{0.70, 1.12};
  for (const auto& x : {three, two}) {
    const Synthetic s = synthesise(x, wave, Kr, 7.0, 0.4, 100.0, 40.0, 0.002, 11);
    const analysis::RegularReflection r = analysis::reflection_regular(x, s.t, s.eta, f, k_of(f), 4.84);
    EXPECT_EQ(r.method, x.size() == 2 ? "Goda & Suzuki 1976" : "Mansard & Funke 1980");
    EXPECT_NEAR(r.H_incident / H, 1.0, 0.02) << x.size();
    EXPECT_NEAR(r.H_reflected / (Kr * H), 1.0, 0.02) << x.size();
    EXPECT_NEAR(r.Kr / Kr, 1.0, 0.02) << x.size();
    EXPECT_GT(r.conditioning, analysis::reflection_min_conditioning());
  }
}

TEST(Reflection, RegularWaveFullyStandingAndPurelyProgressive) {
  const double f = 1 / 2.42, H = 0.1;
  const std::vector<double> x{0.70, 1.12, 1.75};
  const std::vector<sph::WaveComponent> wave{{f, H / 2, 0.0}};
  const Synthetic progressive = synthesise(x, wave, 0.0, 0.0, 0.0, 100.0, 30.0, 0.0, 1);
  const auto p = analysis::reflection_regular(x, progressive.t, progressive.eta, f, k_of(f), 0.0);
  EXPECT_NEAR(p.H_incident, H, 1e-6);
  EXPECT_NEAR(p.Kr, 0.0, 1e-5);
  const Synthetic standing = synthesise(x, wave, 1.0, 11.0, 0.0, 100.0, 30.0, 0.0, 1);
  const auto st = analysis::reflection_regular(x, standing.t, standing.eta, f, k_of(f), 0.0);
  EXPECT_NEAR(st.Kr, 1.0, 1e-5);
}

TEST(Reflection, IrregularJonswapIncidentAndReflectedSpectraWithNoise) {
  // a JONSWAP sea (Hm0 = 0.08 m, Tp = 2 s, gamma 3.3) between 0.5 and 2.5 fp, Kr = 0.3 with
  // the phase of a reflector at x = 7 m, white noise of 5 % of the sea's standard deviation,
  // 600 s at 100 Hz; the record's true m0 is sum a^2 / 2 = (Hm0 / 4)^2
  sph::JonswapSea sea;
  sea.hm0 = 0.08;
  sea.tp = 2.0;
  sea.components = 300;
  sea.seed = 5;
  const auto comps = sph::jonswap_components(sea).components;
  const double Kr = 0.3, fs = 25.0;
  const double f_lo = 0.5 / sea.tp - 0.03, f_hi = 2.5 / sea.tp + 0.03;  // a little wider: the windows' leakage
  // three gauges on Mansard & Funke's rules at Lp = 4.1 m (x12 = 0.42, x13 = 1.05 m), and two
  // 0.42 m apart (0.05 < dx/L < 0.45 over the whole band: nothing excluded)
  const std::vector<double> three{0.70, 1.12, 1.75}, two{0.70, 1.12};
  for (const auto& x : {three, two}) {
    const Synthetic s = synthesise(x, comps, Kr, 7.0, 0.9, fs, 600.0, 0.05 * sea.hm0 / 4, 3);
    const analysis::IrregularReflection r = analysis::reflection_irregular(x, s.eta, fs, 1024, f_lo, f_hi, k_of);
    EXPECT_TRUE(r.excluded.empty()) << x.size();
    EXPECT_NEAR(r.Hm0_incident / sea.hm0, 1.0, 0.02) << x.size();
    EXPECT_NEAR(r.Hm0_reflected / (Kr * sea.hm0), 1.0, 0.02) << x.size();
    EXPECT_NEAR(r.Kr / Kr, 1.0, 0.02) << x.size();
    EXPECT_EQ(r.method, x.size() == 2 ? "Goda & Suzuki 1976" : "Mansard & Funke 1980");
  }
}

TEST(Reflection, TwoGaugesExcludeTheSingularSpacings) {
  // 1.0 m apart: dx/L passes 0.45 inside the band; the bins beyond are excluded, exactly
  // where sin^2 k dx < sin^2(0.1 pi), and over the bins kept the heights are still right
  sph::JonswapSea sea;
  sea.hm0 = 0.08;
  sea.tp = 2.0;
  sea.components = 300;
  sea.seed = 9;
  const auto comps = sph::jonswap_components(sea).components;
  const double fs = 25.0, Kr = 0.3;
  const std::vector<double> x{0.70, 1.70};
  const Synthetic s = synthesise(x, comps, Kr, 7.0, 0.9, fs, 600.0, 0.0, 1);
  const analysis::IrregularReflection r = analysis::reflection_irregular(x, s.eta, fs, 1024, 0.22, 1.28, k_of);
  ASSERT_FALSE(r.excluded.empty());
  double m0_kept = 0;  // the record's energy in the kept bins
  for (std::size_t m = 0; m < r.valid.size(); ++m) {
    const double f = r.incident.f[m];
    if (f < 0.22 || f > 1.28) continue;
    const double s2 = std::pow(std::sin(k_of(f) * 1.0), 2);
    EXPECT_EQ(bool(r.valid[m]), s2 >= analysis::reflection_min_conditioning()) << f;
    if (!r.valid[m]) continue;
    for (const auto& c : comps)
      if (std::abs(c.f - f) <= 0.5 * r.incident.df) m0_kept += 0.5 * c.amplitude * c.amplitude;
  }
  // the first excluded range starts where dx/L = 0.45 (L at the bin centres)
  const double f_045 = [] {
    double lo = 0.3, hi = 1.3;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (k_of(mid) * 1.0 / (2 * pi) < 0.45 ? lo : hi) = mid;
    }
    return lo;
  }();
  EXPECT_NEAR(r.excluded.front()[0], f_045, r.incident.df);
  EXPECT_GT(r.excluded_energy_fraction, 0.0);
  EXPECT_NEAR(r.Hm0_incident / (4 * std::sqrt(m0_kept)), 1.0, 0.02);
  EXPECT_NEAR(r.Kr / Kr, 1.0, 0.02);
}

// ---- `surfsph waves`: the gauges it picks and what it reports ----

namespace {

// A run folder: case.toml and a gauges.h5 of named gauges (x, bed z) with eta(t) + 0.34 m.
struct GaugeSpec {
  std::string name;
  double x, z_bed;
  std::vector<double> eta;
};
void write_run(const std::filesystem::path& dir, const std::string& case_text, const std::vector<double>& t, const std::vector<GaugeSpec>& gs) {
  std::ofstream(dir / "case.toml") << case_text;
  grid::SeriesFile f(dir / "gauges.h5");
  const int t_id = f.add_series("t", {}, grid::Storage::float64, "s");
  std::vector<int> ids;
  for (const GaugeSpec& g : gs) {
    const std::string p = "gauges/" + g.name;
    ids.push_back(f.add_series(p + "/eta_kernel", {}, grid::Storage::float64, "m"));
    ids.push_back(f.add_series(p + "/eta_top", {}, grid::Storage::float64, "m"));
    f.set_attribute(p, "x_m", g.x);
    f.set_attribute(p, "z_bed_m", g.z_bed);
  }
  f.start_appending();
  for (std::size_t j = 0; j < t.size(); ++j) {
    f.append(t_id, &t[j]);
    for (std::size_t i = 0; i < gs.size(); ++i) {
      const double v = 0.34 + gs[i].eta[j];
      f.append(ids[2 * i], &v);
      f.append(ids[2 * i + 1], &v);
    }
  }
  f.close();
}

// A 6 m tank, flat for 2 m (the toe), then 1:20; water 0.34 m deep.
std::string flume_case(const std::string& wavemaker) {
  return R"(
[geometry]
tank_length = 6.0
tank_height = 0.6
bed = [[0.0, 0.0], [2.0, 0.0], [6.0, 0.2]]
[[geometry.fluid]]
x = [0.0, 6.0]
z = [0.0, 0.34]
[sph]
dx = 0.02
[wavemaker]
)" + wavemaker + R"(
[time]
t_end = 200.0
)";
}

}  // namespace

TEST(WavesReflection, RegularRunPicksTheFlatBedGaugesAndReportsKr) {
  // R1-R3 and G1 on the flat bed get the reflection; P0 (0.3 m: within 2 d of the paddle) and
  // S1 (on the slope) do not
  const double T = 2.0, f = 1 / T, H = 0.08, Kr = 0.25;
  const std::vector<sph::WaveComponent> wave{{f, H / 2, 0.3}};
  const std::vector<double> xs{0.3, 0.7, 1.094, 1.12, 1.75, 3.0};
  const Synthetic s = synthesise(xs, wave, Kr, 5.0, 0.2, 100.0, 40.0, 0.001, 4);
  std::vector<GaugeSpec> gs{{"P0", 0.3, 0.0, s.eta[0]}, {"R1", 0.7, 0.0, s.eta[1]}, {"G1", 1.094, 0.0, s.eta[2]},
                            {"R2", 1.12, 0.0, s.eta[3]}, {"R3", 1.75, 0.0, s.eta[4]}, {"S1", 3.0, 0.05, s.eta[5]}};
  const auto dir = surfsph::testing::scratch_dir("waves_reflection_regular");
  write_run(dir, flume_case("period = 2.0\nheight = 0.08"), s.t, gs);
  app::WavesRequest req;
  req.run = dir;
  const app::WavesReport rep = app::waves_command(req);
  ASSERT_TRUE(rep.reflection.has_value()) << rep.summary;
  const app::ReflectionReport& r = *rep.reflection;
  EXPECT_EQ(r.gauges, (std::vector<std::string>{"R1", "G1", "R2", "R3"}));
  EXPECT_EQ(r.method, "Mansard & Funke 1980");
  EXPECT_NEAR(r.x_toe_m, 2.0, 1e-12);
  EXPECT_NEAR(r.H_incident_m / H, 1.0, 0.02);
  EXPECT_NEAR(r.Kr / Kr, 1.0, 0.02);
  EXPECT_NE(rep.summary.find("R1 (0.7), G1 (1.094), R2 (1.12), R3 (1.75)"), std::string::npos) << rep.summary;
  std::ifstream in(dir / "waves" / "waves.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["reflection"]["Kr"].get<double>(), r.Kr, 1e-12);
  EXPECT_TRUE(j["irregular"].is_null());

  // two gauges on the flat: Goda & Suzuki; one: nothing
  const auto dir2 = surfsph::testing::scratch_dir("waves_reflection_two");
  write_run(dir2, flume_case("period = 2.0\nheight = 0.08"), s.t, {gs[0], gs[1], gs[3], gs[5]});
  req.run = dir2;
  const app::WavesReport rep2 = app::waves_command(req);
  ASSERT_TRUE(rep2.reflection.has_value());
  EXPECT_EQ(rep2.reflection->method, "Goda & Suzuki 1976");
  EXPECT_NEAR(rep2.reflection->Kr / Kr, 1.0, 0.02);
  const auto dir1 = surfsph::testing::scratch_dir("waves_reflection_one");
  write_run(dir1, flume_case("period = 2.0\nheight = 0.08"), s.t, {gs[0], gs[1], gs[5]});
  req.run = dir1;
  const app::WavesReport rep1 = app::waves_command(req);
  EXPECT_FALSE(rep1.reflection.has_value());
  EXPECT_EQ(rep1.summary.find("reflection"), std::string::npos);
}

TEST(WavesReflection, JonswapRunReportsTheSeaAndItsReflection) {
  // the case's sea (Hm0 = 0.06 m, Tp = 1.6 s) at R1-R3 with Kr = 0.2, 200 s at 50 Hz
  sph::JonswapSea sea;
  sea.hm0 = 0.06;
  sea.tp = 1.6;
  sea.seed = 7;
  const auto comps = sph::jonswap_components(sea).components;
  const std::vector<double> xs{0.7, 1.12, 1.75};
  const double Kr = 0.2;
  const Synthetic s = synthesise(xs, comps, Kr, 5.0, 0.5, 50.0, 200.0, 0.0005, 2);
  const auto dir = surfsph::testing::scratch_dir("waves_reflection_jonswap");
  write_run(dir, flume_case("spectrum = \"jonswap\"\nhm0 = 0.06\ntp = 1.6\nseed = 7"), s.t,
            {{"R1", 0.7, 0.0, s.eta[0]}, {"R2", 1.12, 0.0, s.eta[1]}, {"R3", 1.75, 0.0, s.eta[2]}});
  app::WavesRequest req;
  req.run = dir;
  const app::WavesReport rep = app::waves_command(req);
  ASSERT_TRUE(rep.reflection.has_value()) << rep.summary;
  const app::ReflectionReport& r = *rep.reflection;
  EXPECT_TRUE(r.irregular);
  EXPECT_NEAR(r.f_lo_Hz, 0.5 / 1.6, 1e-12);
  EXPECT_NEAR(r.f_hi_Hz, 2.5 / 1.6, 1e-12);
  // over a record shorter than the sea's repeat period the incident Hm0 is the record's, not
  // exactly the target's: Kr, a ratio, is the sharper check
  EXPECT_NEAR(r.H_incident_m / sea.hm0, 1.0, 0.06);
  EXPECT_NEAR(r.Kr / Kr, 1.0, 0.03);
  ASSERT_EQ(rep.irregular.size(), 3u);
  for (const app::GaugeIrregular& gi : rep.irregular) {
    EXPECT_NEAR(gi.Tp_s / sea.tp, 1.0, 0.06);
    EXPECT_GT(gi.Hm0_linear_m, 0.0);  // on the flat bed
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "waves" / "irregular.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "waves" / "spectra.csv"));
  std::ifstream in(dir / "waves" / "waves.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["irregular"].is_object());
  EXPECT_EQ(j["irregular"]["gauges"].size(), 3u);
  EXPECT_TRUE(j["reflection"]["excluded_Hz"].is_array());
}
