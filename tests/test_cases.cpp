// The project's cases against their references: a short still tank and a coarse dam break.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/series.hpp"
#include "app/case_run.hpp"
#include "app/waves_command.hpp"
#include "cases/geometry.hpp"
#include "grid/series_file.hpp"
#include "sph/eos_tait.hpp"
#include "testing.hpp"

using namespace surfsph;

TEST(StillTank, StaysStillShortVersion) {
  // cases/still_tank.toml at its resolution over 2 s after its 4 s settling (the case runs
  // 5 s; `surfsph-bench still-tank` reports it)
  cases::CaseConfig c = surfsph::testing::load_project_case("still_tank.toml");
  c.t_end = 2.0;
  c.output.diagnostics_interval = 0.01;
  const auto out = surfsph::testing::scratch_dir("still_tank_run");
  app::CaseRun run(c, {.out_dir = out, .threads = 2, .progress = false});
  const app::RunResult r = run.run();
  const double d = c.geometry.fluid.front().z1, g = c.solver.g;
  const double p_ref = c.solver.rho0 * g * d, u_ref = std::sqrt(g * d);
  double p_err = 0, u_max = 0;
  for (const auto& row : r.diagnostics) {
    p_err = std::max(p_err, std::abs(row.p_bed / p_ref - 1.0));
    u_max = std::max(u_max, row.d.u_max);
    EXPECT_EQ(row.outside_tank, 0u) << "t = " << row.t;
  }
  EXPECT_LT(p_err, 0.02);
  EXPECT_LT(u_max, 0.02 * u_ref);
  // kinetic energy does not grow: the second half holds no more than the first
  const std::size_t n = r.diagnostics.size();
  double k1 = 0, k2 = 0;
  for (std::size_t i = 0; i < n; ++i) (i < n / 2 ? k1 : k2) += r.diagnostics[i].d.kinetic;
  EXPECT_LE(k2 / (n - n / 2), k1 / (n / 2));
  EXPECT_EQ(r.lost, 0u);

  // the gauges (SPEC §3), read back from gauges.h5: every sample's eta, by both
  // definitions, within dx/2 of the still level; projected pressure at depth (nodes whose
  // kernel support reaches neither bed nor surface) within 2 % of rho0 g (d - z)
  const grid::SeriesReader gauges(out / "gauges.h5");
  const std::size_t samples = gauges.read("t").values.size();
  EXPECT_GE(samples, 200u);  // 100 Hz over 2 s
  const double dx = c.solver.dx, reach = 2 * c.solver.h;
  for (const std::string& name : gauges.members("gauges")) {
    const std::string gg = "gauges/" + name;
    double eta_err = 0, p_err = 0;
    for (const char* eta : {"/eta_top", "/eta_kernel"})
      for (double v : gauges.read(gg + eta).values) eta_err = std::max(eta_err, std::abs(v - d));
    const std::vector<double> z = gauges.read(gg + "/z").values;
    const grid::SeriesData p = gauges.read(gg + "/p");
    const std::size_t K = z.size();
    ASSERT_EQ(p.values.size(), samples * K);
    for (std::size_t row = 0; row < samples; ++row)
      for (std::size_t k = 0; k < K; ++k)
        if (z[k] >= reach && z[k] <= d - reach)
          p_err = std::max(p_err, std::abs(p.values[row * K + k] / (c.solver.rho0 * g * (d - z[k])) - 1));
    std::printf("  gauge %s: max |eta - d| %.2e m, max pressure error at depth %.2f %%\n", name.c_str(), eta_err, 100 * p_err);
    EXPECT_LT(eta_err, 0.5 * dx) << name;
    EXPECT_LT(p_err, 0.02) << name;
  }
}

TEST(DamBreak, LobovskyFrontAtTenMillimetres) {
  // Reference: two established SPH codes with these settings give an RMS of 0.075 for
  // X_sim - X_exp over the measured points with T <= 2.5 (issue 2).
  cases::CaseConfig c = surfsph::testing::load_project_case("dambreak_lobovsky.toml");
  ASSERT_DOUBLE_EQ(c.solver.dx, 0.01);
  c.t_end = 0.45;  // T = 2.57: the compared points end at T = 2.5 (the case goes on to the impact)
  app::CaseRun run(c, {.threads = 2, .progress = false});
  const app::RunResult r = run.run();
  const auto [sim, exp, m] = surfsph::testing::lobovsky_front(c, r.front);
  EXPECT_GT(m.points, 100u);
  EXPECT_NEAR(m.rms, 0.075, 0.02);
  // the surge is physical: it moves ahead of the gate at about the shallow-water speed
  EXPECT_NEAR(analysis::interpolate(sim, 2.0), analysis::interpolate(exp, 2.0), 0.1);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_EQ(r.outside_tank_max, 0u);
}

// The reference codes' figures at 10 mm (issue 2: RMS 0.075, X(T = 1, 1.5, 2) = 0.89 / 1.64 /
// 2.45) within 0.02, with the case's settings and SPEC's XSPH (eps = 0.5, SPEC §2). Without
// XSPH the front is 0.06-0.1 behind theirs at T = 1.5-2 whatever else is changed (README,
// "Dam break"), so this fails when XSPH is off or moves particles by anything but the
// smoothed velocity. Measured: RMS 0.086, X = 0.875 / 1.623 / 2.454, the same for CFL 0.18-0.22.
TEST(DamBreak, ReferenceCodesFrontWithSpecXsphAtTenMillimetres) {
  cases::CaseConfig c = cases::load_case(surfsph::testing::source_path("cases/dambreak_lobovsky.toml"),
                                         {"sph.xsph_epsilon=0.5", "time.t_end=0.45", "output.particles=false",
                                          "probes.interval=0.01", "grid.vti_interval=0.45"});  // the front only
  app::CaseRun run(c, {.threads = 2, .progress = false});
  const app::RunResult r = run.run();
  const auto [sim, exp, m] = surfsph::testing::lobovsky_front(c, r.front);
  EXPECT_GT(m.points, 100u);
  EXPECT_NEAR(m.rms, 0.075, 0.02);
  EXPECT_NEAR(analysis::interpolate(sim, 1.0), 0.89, 0.02);
  EXPECT_NEAR(analysis::interpolate(sim, 1.5), 1.64, 0.02);
  EXPECT_NEAR(analysis::interpolate(sim, 2.0), 2.45, 0.02);
  std::printf("  RMS %.4f, X(T = 1, 1.5, 2) = %.3f / %.3f / %.3f\n", m.rms, analysis::interpolate(sim, 1.0),
              analysis::interpolate(sim, 1.5), analysis::interpolate(sim, 2.0));
  EXPECT_EQ(r.lost, 0u);
}

// The SF05 flume, short and coarse: dx = 20 mm, the ramp over one period, five periods. G1's
// zero-upcrossing height over the complete waves after the ramp and the travel time (from t = 2T)
// against the target H = 0.105 m within 10 %: at 20 mm the wave is 5 particles high, and the
// two reference codes at this dx give +1 % and +3 % at G1 after 12 periods (issue 4), so 10 %
// leaves room for the shorter window without hiding a wrong stroke (Madsen's correction
// beyond its range reads 18 % high, a halved stroke 50 % low). Mass is exact and nothing is
// lost. The mDBC walls' surface is the bed line itself, and in the swash a few particles sit
// up to a fifth of dx under it (dynamic walls held them above: docs/validation/sf05_breaking.md):
// at the end none is deeper than dx/4.
TEST(Flume, CoarseSF05WaveHeightAtG1) {
  const auto out = surfsph::testing::scratch_dir("flume_coarse");
  cases::CaseConfig c = cases::load_case(surfsph::testing::source_path("cases/sf05.toml"),
                                         {"sph.dx=0.02", "wavemaker.ramp_periods=1", "time.t_end=12.1", "time.settle=0.5",
                                          "output.particles=false", "grid.vti_interval=5.0",
                                          "gauges.fields=[\"u\"]"});
  app::CaseRun run(c, {.out_dir = out, .threads = 2, .progress = false});
  const app::RunResult r = run.run();
  ASSERT_TRUE(r.completed()) << r.status;
  EXPECT_EQ(r.mass_drift, 0.0);
  EXPECT_EQ(r.lost, 0u);
  const sph::Particles& P = run.simulation().particles();
  double deepest = 0;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) deepest = std::max(deepest, c.geometry.bed_z(P.x[a]) - P.z[a]);
  std::printf("  fluid outside the tank: at most %zu particles in the run; at the end the deepest %.4f m under the bed\n",
              r.outside_tank_max, deepest);
  EXPECT_LT(deepest, 0.25 * c.solver.dx);
  app::WavesRequest req;
  req.run = out;
  req.warmup_periods = 1;
  const app::WavesReport w = app::waves_command(req);
  const auto it = std::find_if(w.gauges.begin(), w.gauges.end(), [](const app::GaugeWaves& g) { return g.gauge == "G1"; });
  ASSERT_NE(it, w.gauges.end());
  const app::GaugeWaves& g1 = *it;
  std::printf("  G1: %zu waves from t = %.2f s, H = %.4f m (target 0.105), a2/a1 = %.3f, set-up %.4f m\n", g1.waves, g1.t_start_s,
              g1.H_m, g1.a2_over_a1, g1.setup_m);
  EXPECT_GE(g1.waves, 2u);
  EXPECT_NEAR(g1.H_m, 0.105, 0.1 * 0.105);
}

// `surfsph check`'s cost estimate against measured runs (docs/performance.md): the 10 mm flume
// (laminar + SPS, Fourtakas diffusion) runs at 5.5-6.4 M force evaluations/s on 2 threads, and
// 1.103x slower a step with the renormalised gradient where the support is cut (as shipped);
// the 20 mm flume (h = 1.72 dx, mDBC, CFL 0.3, symplectic) took 28 720 steps to t = 14.52 s
// after 1 847 of settling. The estimate counts steps at rest, a lower bound: the breaking
// waves' speeds and accelerations shorten the step by about a tenth. The plain dam-break
// scheme runs at 8.3-9.1 M/s at 80 k particles.
TEST(Estimate, CostFollowsTheScheme) {
  cases::CaseConfig flume = surfsph::testing::load_project_case("sf05.toml");
  const app::CaseEstimate e = app::estimate(flume);
  ASSERT_TRUE(flume.solver.renormalise_where_cut);
  EXPECT_NEAR(e.rate, 5.9e6 / 1.103, 0.05 * 5.9e6 / 1.103);
  cases::CaseConfig fourtakas = flume;
  fourtakas.solver.renormalise_where_cut = false;
  EXPECT_NEAR(app::estimate(fourtakas).rate, 5.9e6, 0.05 * 5.9e6);
  EXPECT_NEAR(e.wall_s, e.force_evaluations / e.rate, 1e-6 * e.wall_s);
  const cases::CaseConfig coarse = cases::load_case(surfsph::testing::source_path("cases/sf05.toml"),
                                                    {"sph.dx=0.02", "time.t_end=14.52", "time.integrator=\"symplectic\""});
  const app::CaseEstimate ec = app::estimate(coarse);
  const double measured = 28720.0 + 1847.0;
  EXPECT_LE(double(ec.steps), measured);
  EXPECT_GT(double(ec.steps), 0.85 * measured);
  // one force evaluation per step instead of two
  const cases::CaseConfig leapfrog = cases::load_case(surfsph::testing::source_path("cases/sf05.toml"),
                                                      {"sph.dx=0.02", "time.t_end=14.52", "time.integrator=\"leapfrog\""});
  EXPECT_DOUBLE_EQ(app::estimate(leapfrog).force_evaluations, 0.5 * ec.force_evaluations);
  const cases::CaseConfig dam = surfsph::testing::load_project_case("dambreak_lobovsky.toml");
  EXPECT_GT(app::expected_rate(dam.solver), 8.3e6);
  EXPECT_LT(app::expected_rate(dam.solver), 9.1e6);
}

// A fluid block whose height is not a whole number of spacings: the lattice stops short of
// the block's top, and its pressure is hydrostatic below the lattice's own top (the water
// starts at rest instead of springing up to the nominal level); `check` says so, naming
// the block and the side.
TEST(Scene, HydrostaticBelowTheLatticeTop) {
  const cases::CaseConfig c = cases::load_case(surfsph::testing::source_path("cases/still_tank.toml"), {"sph.dx=0.015"});
  const cases::Scene s = cases::build_scene(c);
  const sph::TaitEos eos(c.solver.rho0, c.solver.c0, c.solver.gamma);
  double z_top = -1;
  for (std::size_t a = 0; a < s.particles.size(); ++a)
    if (s.particles.kind[a] == sph::Kind::fluid) z_top = std::max(z_top, s.particles.z[a]);
  EXPECT_NEAR(z_top, 0.33 - 0.0075, 1e-12);  // 22 rows of 15 mm, not 0.34 m
  for (std::size_t a = 0; a < s.particles.size(); ++a) {
    if (s.particles.kind[a] == sph::Kind::fluid) {
      ASSERT_NEAR(eos.pressure(s.particles.rho[a]), c.solver.rho0 * c.solver.g * (0.33 - s.particles.z[a]), 1e-6);
    }
  }
  const std::vector<std::string> w = cases::lattice_warnings(c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("geometry.fluid[0]: its height"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("to z = 0.33 m"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("its length"), std::string::npos) << w[1];
  EXPECT_TRUE(cases::lattice_warnings(cases::load_case(surfsph::testing::source_path("cases/still_tank.toml"))).empty());
  const auto r = surfsph::testing::run_surfsph("check " + surfsph::testing::source_path("cases/still_tank.toml").string() +
                                               " --set sph.dx=0.015");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning        geometry.fluid[0]: its height"), std::string::npos) << r.output;
}
