// The dissipation test's pieces (issue 23 §2): the standing wave's initial state against
// linear theory, the decay measurement on a signal of known decay, a coarse run of the
// benchmark, particle shifting (sph/shifting_sun2017.hpp) and the repulsive paddle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "app/case_run.hpp"
#include "bench/bench.hpp"
#include "cases/geometry.hpp"
#include "grid/series_file.hpp"
#include "sph/piston_wavemaker.hpp"
#include "sph/kernels.hpp"
#include "sph/scheme.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {

// A run and the simulation it leaves (its last particles).
struct Finished {
  std::unique_ptr<app::CaseRun> run;
  app::RunResult result;
  const sph::Particles& particles() const { return run->simulation().particles(); }
};
Finished run(const cases::CaseConfig& c) {
  Finished f{std::make_unique<app::CaseRun>(c, app::RunOptions{.threads = 2, .progress = false}), {}};
  f.result = f.run->run();
  return f;
}

}  // namespace

// ω² = g k tanh kd for the shipped tank; at t = 0 the wave's energy, ρ g a² L / 4, is all
// kinetic; a quarter period later it is nearly all potential.
TEST(StandingWave, StartsWithTheLinearWavesEnergyAndTurnsItPotential) {
  cases::CaseConfig c = surfsph::testing::load_project_case("standing_wave.toml", {"sph.dx=0.02", "time.settle=0.3", "time.t_end=0.45",
                                                                          "output.diagnostics_interval=0.01"});
  const cases::StandingWave w = cases::standing_wave(c);
  EXPECT_NEAR(w.k, std::numbers::pi / 1.42, 1e-12);
  EXPECT_NEAR(w.omega * w.omega, 9.81 * w.k * std::tanh(w.k * 0.34), 1e-9);
  const app::RunResult r = run(c).result;
  ASSERT_TRUE(r.completed()) << r.status;
  const double e_lin = 1000.0 * 9.81 * 0.017 * 0.017 * 1.42 / 4.0;
  EXPECT_NEAR(r.diagnostics.front().d.kinetic / e_lin, 1.0, 0.01);
  double k_quarter = 1e30;  // around a quarter period (the coarse wave runs fast)
  for (const auto& row : r.diagnostics)
    if (row.t > 0.15 * w.period() && row.t < 0.35 * w.period()) k_quarter = std::min(k_quarter, row.d.kinetic);
  EXPECT_LT(k_quarter / e_lin, 0.5);
}

// A kinetic energy K(t) = E e^{-2γt} cos²(ωt) + a noise floor, sampled like the diagnostics:
// the measurement gives back γ and the period.
TEST(StandingWave, DecayMeasurementRecoversAKnownRateAndPeriod) {
  const cases::StandingWave w = cases::StandingWave::make(0.017, 1, 1.42, 0.34, 0.0, 9.81);
  const double gamma = 0.05, T = w.period(), E = 1000.0 * 9.81 * w.a * w.a * 1.42 / 4.0;
  app::RunResult r;
  for (int i = 0; i <= 800; ++i) {
    app::DiagnosticsRow row{};
    row.t = i * T / 80.0;
    const double c = std::cos(w.omega * row.t), s = std::sin(w.omega * row.t), decay = std::exp(-2 * gamma * row.t);
    row.d.kinetic = E * decay * c * c + 1e-4 * E;
    row.d.potential = 800.0 + E * decay * s * s;
    r.diagnostics.push_back(row);
  }
  sph::Particles P;  // no particles: no noise figure
  const bench::StandingWaveDecay d = bench::standing_wave_decay(r, P, w, 1000.0, 9.81, 1.42);
  EXPECT_NEAR(d.gamma, gamma, 0.002);
  EXPECT_NEAR(d.period / T, 1.0, 0.002);
  EXPECT_NEAR(d.loss_per_period, 1 - std::exp(-gamma * T), 0.003);
  EXPECT_NEAR(d.energy_start / d.energy_linear, 1.0, 1e-3);
}

// The benchmark's coarse row (d/dx = 17, four periods) with the flume's scheme (h = 1.72 dx,
// mDBC walls): the period within 2 % of linear theory and a loss per period above the viscous
// one but below 6 % (h = 1.3 dx with dynamic walls loses 13 %: docs/validation/dissipation.md).
// The one-evaluation leapfrog (sph/leapfrog_integrator.hpp) keeps that loss within 0.01 per
// period and the period within 0.5 % at half the force evaluations.
TEST(StandingWave, CoarseFlumeSchemeLossAndPeriodWithBothIntegrators) {
  cases::CaseConfig c = surfsph::testing::load_project_case("standing_wave.toml", {"sph.dx=0.02", "time.settle=0.5"});
  const cases::StandingWave w = cases::standing_wave(c);
  c.t_end = 4 * w.period();
  c.output.particles = false;
  c.coupling.gauges.gauges.clear();
  c.output.diagnostics_interval = w.period() / 80;
  auto measure = [&](sph::IntegratorType integrator) {
    c.solver.integrator = integrator;
    const Finished f = run(c);
    EXPECT_TRUE(f.result.completed()) << f.result.status;
    return std::make_pair(bench::standing_wave_decay(f.result, f.particles(), w, 1000.0, 9.81, 1.42), f.result.force_evaluations);
  };
  const auto [s, s_evals] = measure(sph::IntegratorType::symplectic);
  const auto [l, l_evals] = measure(sph::IntegratorType::leapfrog);
  std::printf("  d/dx = 17: loss per period %.4f (symplectic) %.4f (leapfrog), T/T_lin - 1 %.4f / %.4f, noise %.3f / %.3f, "
              "force evaluations %lld / %lld\n", s.loss_per_period, l.loss_per_period, s.period / w.period() - 1,
              l.period / w.period() - 1, s.noise, l.noise, (long long)s_evals, (long long)l_evals);
  EXPECT_NEAR(s.period / w.period(), 1.0, 0.02);
  EXPECT_GT(s.loss_per_period, 1 - std::exp(-w.decay_interior(1e-6) * w.period()));
  EXPECT_LT(s.loss_per_period, 0.06);
  EXPECT_NEAR(l.loss_per_period, s.loss_per_period, 0.01);
  EXPECT_NEAR(l.period / s.period, 1.0, 0.005);
  EXPECT_LT(double(l_evals), 0.55 * double(s_evals));
}

// Shifting moves a disordered lattice towards uniform particle concentration, and leaves the
// free surface where it is (no shift across it).
TEST(Shifting, RegularisesADisorderedLatticeAndKeepsTheSurface) {
  cases::CaseConfig c = surfsph::testing::load_project_case("still_tank.toml", {"sph.dx=0.02", "sph.shifting=\"sun2017\"", "sph.kernel=\"wendland\""});
  cases::Scene scene = cases::build_scene(c);
  sph::Particles& P = scene.particles;
  const double dx = c.solver.dx;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-0.15 * dx, 0.15 * dx);
  double top = 0;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) top = std::max(top, P.z[a]);
  std::vector<std::size_t> surface;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::fluid) continue;
    if (P.z[a] > top - 0.5 * dx) { surface.push_back(a); continue; }  // the top row stays on its line
    P.x[a] += jitter(gen);
    P.z[a] += jitter(gen);
  }
  auto scheme = sph::make_scheme(c.solver);
  const sph::Wendland K(c.solver.h);
  // spread of the kernel sum over the interior (away from walls and surface)
  auto spread = [&]() {
    grid::CellList cells(scene.box, scheme->support(), 1);
    std::vector<std::uint8_t> skip(P.size(), 0);
    cells.build(P.x, P.z, skip);
    double s = 0, s2 = 0;
    int n = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
      if (P.kind[a] != sph::Kind::fluid || P.z[a] < 0.1 || P.z[a] > top - 0.1 || P.x[a] < 0.1 || P.x[a] > 0.9) continue;
      double sum = P.m[a] / P.rho[a] * K.W(0);
      cells.for_each_neighbour(P.x[a], P.z[a], scheme->support(), P.x, P.z, int(a),
                               [&](int b, double, double, double r2) { sum += P.m[b] / P.rho[b] * K.W(std::sqrt(r2)); });
      s += sum; s2 += sum * sum; ++n;
    }
    return std::sqrt(s2 / n - (s / n) * (s / n));
  };
  const double before = spread();
  std::vector<double> z_surface;
  for (std::size_t a : surface) z_surface.push_back(P.z[a]);
  const std::vector<double> x_start = P.x, z_start = P.z;
  for (int k = 0; k < 100; ++k) {
    grid::CellList cells(scene.box, scheme->support(), 1);
    std::vector<std::uint8_t> skip(P.size(), 0);
    cells.build(P.x, P.z, skip);
    scheme->shift_particles(P, cells, 0.3 * 0.1 * 4 * c.solver.h * c.solver.h);
  }
  const double after = spread();
  std::printf("  kernel-sum spread over the interior: %.4f -> %.4f\n", before, after);
  EXPECT_LT(after, 0.5 * before);
  double worst = 0, moved = 0;
  int n = 0;
  for (std::size_t i = 0; i < surface.size(); ++i) worst = std::max(worst, std::abs(P.z[surface[i]] - z_surface[i]));
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid && P.z[a] < top - 2 * dx) moved += std::hypot(P.x[a] - x_start[a], P.z[a] - z_start[a]), ++n;
  moved /= n;
  std::printf("  interior particles moved %.4f dx on average, the surface row %.4f dx off its line at most\n", moved / dx, worst / dx);
  EXPECT_LT(worst, 0.25 * moved);  // the surface row moves along the surface, not off it
}

// Shifting a still lattice under a flat surface moves nothing up: the rows under the surface,
// whose supports the surface cuts (at h = 1.72 dx the first has lambda = 0.77, above the 0.75 of
// the interior), shift along it only.
TEST(Shifting, KeepsAStillLatticeUnderAFlatSurfaceWhereItIs) {
  cases::CaseConfig c = surfsph::testing::load_project_case(
      "still_tank.toml", {"sph.dx=0.02", "sph.shifting=\"sun2017\"", "sph.kernel=\"wendland\"", "sph.dx_over_h=0.58"});
  cases::Scene scene = cases::build_scene(c);
  sph::Particles& P = scene.particles;
  const double dx = c.solver.dx;
  auto scheme = sph::make_scheme(c.solver);
  const std::vector<double> z_start = P.z;
  double top = 0;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) top = std::max(top, P.z[a]);
  for (int k = 0; k < 200; ++k) {
    grid::CellList cells(scene.box, scheme->support(), 1);
    std::vector<std::uint8_t> skip(P.size(), 0);
    cells.build(P.x, P.z, skip);
    scheme->shift_particles(P, cells, 0.3 * 0.1 * 4 * c.solver.h * c.solver.h);
  }
  double rise = 0, worst = 0;
  int n = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::fluid) continue;
    rise += P.z[a] - z_start[a];
    ++n;
    // away from the side walls' corners with the surface
    if (P.x[a] > 0.1 && P.x[a] < 0.9) worst = std::max(worst, std::abs(P.z[a] - z_start[a]));
  }
  rise /= n;
  std::printf("  after 200 shifts: mean rise %.2e dx, largest |dz| away from the walls %.2e dx (top row at z = %.3f m)\n", rise / dx,
              worst / dx, top);
  // with the whole shift under the surface: a mean rise of 0.03 dx and 0.07 dx at most
  EXPECT_LT(std::abs(rise), 0.005 * dx);
  EXPECT_LT(worst, 0.02 * dx);
}

// A repulsive paddle is the wall line on x = 0: its particles move, and the water stays in
// front of them (the case once ran to the end with the paddle still and no wave).
TEST(Wavemaker, RepulsivePaddleMovesAndPushesTheWater) {
  cases::CaseConfig c = surfsph::testing::load_project_case(
      "sf05.toml", {"sph.dx=0.02", "boundary.type=\"repulsive\"", "time.settle=0.2", "time.t_end=3.0",
                    "wavemaker.ramp_periods=0.5", "wavemaker.absorption=false"});  // the paddle on its target motion m
  c.output.particles = false;
  c.coupling.grid.enabled = false;
  c.coupling.gauges.gauges.clear();
  c.breaking.enabled = false;
  const cases::Scene scene = cases::build_scene(c);
  std::size_t moving = 0;
  for (std::size_t a = 0; a < scene.particles.size(); ++a)
    if (scene.particles.moving[a]) {
      ++moving;
      EXPECT_NEAR(scene.particles.x[a], 0.0, 1e-12);
      EXPECT_GT(scene.particles.z[a], 0.0);
    }
  EXPECT_GE(moving, std::size_t(0.6 / c.solver.wall_spacing) - 1);
  // run to the paddle's first forward excursion (the ramp shortened to half a period)
  const sph::PistonMotion m = sph::PistonMotion::make(c.wavemaker.period, c.wavemaker.height, c.wavemaker.depth, 9.81,
                                                      c.wavemaker.second_order, c.wavemaker.ramp_periods);
  double t_star = 0.2;
  for (double t = 0.2; t <= c.wavemaker.period; t += 0.01)
    if (m.position(t) > m.position(t_star)) t_star = t;
  c.t_end = t_star;
  const Finished f = run(c);
  const app::RunResult& r = f.result;
  const sph::Particles* P = &f.particles();
  ASSERT_TRUE(r.completed()) << r.status;
  EXPECT_EQ(r.lost, 0u);
  double x_min = 1e30;
  for (std::size_t a = 0; a < P->size(); ++a)
    if (P->kind[a] == sph::Kind::fluid) x_min = std::min(x_min, P->x[a]);
  std::printf("  t = %.2f s: paddle at x = %.4f m, the rearmost fluid at %.4f m\n", t_star, m.position(t_star), x_min);
  EXPECT_GT(m.position(t_star), 3 * c.solver.dx);  // well past the first lattice row (dx/2)
  EXPECT_GT(x_min, m.position(t_star));
}

// Dynamic and mDBC walls as thick as the kernel's reach from the fluid's first row pass; a
// thinner one is named with the layers it needs (h = 1.72 dx: 2h = 3.44 dx, so 3 layers).
TEST(Walls, ThinnerThanTheKernelSupportIsWarned) {
  EXPECT_TRUE(cases::wall_warnings(surfsph::testing::load_project_case("sf05.toml")).empty());  // h = 1.72 dx, 4 layers
  EXPECT_TRUE(cases::wall_warnings(surfsph::testing::load_project_case("sf05.toml", {"sph.dx_over_h=0.77", "boundary.layers=2"})).empty());
  const auto w = cases::wall_warnings(surfsph::testing::load_project_case("sf05.toml", {"boundary.layers=2"}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("boundary.layers = 2"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("use layers >= 3"), std::string::npos) << w[0];
  EXPECT_TRUE(cases::wall_warnings(surfsph::testing::load_project_case("sf05.toml", {"boundary.layers=3"})).empty());
  EXPECT_TRUE(cases::wall_warnings(surfsph::testing::load_project_case("sf05.toml", {"boundary.layers=2", "boundary.type=\"repulsive\""})).empty());
}

// The progressive wave's measurement (bench/progressive.cpp) on gauges of a known wave train:
// eta = (H(x)/2) cos(kx - ωt) with H(x) = H0 e^(-κx), zero before the train arrives (at the
// group velocity) and after the reflected train would (its window excludes both), sampled
// like the run's gauges. The fit recovers κ and H0.
TEST(ProgressiveWave, DecayMeasurementRecoversAKnownRate) {
  cases::CaseConfig c = surfsph::testing::load_project_case("progressive_flume.toml");
  const double T = c.wavemaker.period, depth = c.still_water_level, g = c.solver.g;
  const double k = sph::wavenumber(T, depth, g), omega = 2 * std::numbers::pi / T, lambda = 2 * std::numbers::pi / k;
  const double cg = 0.5 * (omega / k) * (1 + 2 * k * depth / std::sinh(2 * k * depth));
  const double kappa = 0.03 / lambda, H0 = 0.034;  // 3 % of the height lost per wavelength
  const auto dir = surfsph::testing::scratch_dir("progressive_decay");
  {
    grid::SeriesFile f(dir / "gauges.h5");
    const int ts = f.add_series("t", {}, grid::Storage::float64, "s");
    std::vector<int> ids;
    std::vector<double> xs;
    for (const auto& gp : c.coupling.gauges.gauges) {
      const std::string grp = "gauges/" + gp.name;
      f.set_attribute(grp, "x_m", gp.x);
      f.set_attribute(grp, "z_bed_m", 0.0);
      ids.push_back(f.add_series(grp + "/eta_kernel", {}, grid::Storage::float64, "m"));
      xs.push_back(gp.x);
    }
    f.start_appending();
    for (double t = 0; t <= c.t_end + 1e-9; t += 0.01) {
      f.append(ts, &t);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const double x = xs[i];
        const bool incident = t > x / cg + c.wavemaker.ramp_periods * T, reflected = t > (2 * c.geometry.tank_length - x) / cg;
        const double eta = depth + (incident && !reflected ? 0.5 * H0 * std::exp(-kappa * x) * std::cos(k * x - omega * t) : 0.0);
        f.append(ids[i], &eta);
      }
    }
  }
  const bench::ProgressiveDecay p = bench::progressive_decay(dir / "gauges.h5", c);
  EXPECT_NEAR(p.wavelength, lambda, 1e-12);
  EXPECT_GE(p.gauges_used, 8);
  EXPECT_NEAR(p.kappa, kappa, 0.02 * kappa);
  EXPECT_NEAR(p.loss_per_wavelength, 0.03, 0.001);
  EXPECT_NEAR(p.H0 / H0, 1.0, 0.005);
  EXPECT_LT(p.fit_rms, 1e-3);
  // the analytic rates at nu = 1e-6: tiny beside what the scheme loses (docs/validation/dissipation.md)
  EXPECT_NEAR(p.loss_viscous, 1 - std::exp(-2e-6 * k * k * lambda / cg), 1e-15);
  EXPECT_LT(p.loss_viscous, 1e-4);
  EXPECT_LT(p.loss_bed, 0.01);
}

// A variant the reader refuses on the case file's scheme (no density diffusion with mDBC walls)
// becomes a "refused" row and the table goes on; the others load with their keys applied.
TEST(StandingWave, RefusedVariantIsARowNotTheEndOfTheTable) {
  const std::string file = "cases/standing_wave.toml";
  const std::vector<const bench::DissipationVariant*> all = bench::choose_variants({"no_diffusion", "xsph"});
  ASSERT_EQ(all.size(), 2u);
  ::testing::internal::CaptureStdout();
  const std::optional<cases::CaseConfig> refused = bench::load_variant_case(file, all[0]->name, 0.02, all[0]->sets, {});
  const std::string row = ::testing::internal::GetCapturedStdout();
  EXPECT_FALSE(refused.has_value());
  EXPECT_NE(row.find("no_diffusion"), std::string::npos) << row;
  EXPECT_NE(row.find("refused:"), std::string::npos) << row;
  EXPECT_NE(row.find("density diffusion"), std::string::npos) << row;
  const std::optional<cases::CaseConfig> xsph = bench::load_variant_case(file, all[1]->name, 0.02, all[1]->sets, {"time.t_end=0.5"});
  ASSERT_TRUE(xsph.has_value());
  EXPECT_DOUBLE_EQ(xsph->solver.xsph_eps, 0.5);
  EXPECT_DOUBLE_EQ(xsph->solver.dx, 0.02);
}
