// The piston wavemaker (dispersion, transfer function, Madsen's second order, the ramp, the
// paddle particles in a run) and the SPS closure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cases/case_config.hpp"
#include "cases/geometry.hpp"
#include "sph/piston_wavemaker.hpp"
#include "sph/scheme.hpp"
#include "sph/simulation.hpp"
#include "sph/sps_dalrymple_rogers2006.hpp"
#include "testing.hpp"

using namespace surfsph;

TEST(Wavemaker, DispersionAndTransferFunctionForSF05) {
  // SPEC §1: T = 2.42 s at d0 = 0.34 m: k = 1.479 1/m, kd = 0.503, L = 4.247 m, H/S = 0.502,
  // S = 0.209 m for H = 0.105 m
  const double g = 9.81, T = 2.42, d = 0.34;
  const double k = sph::wavenumber(T, d, g), w = 2 * std::numbers::pi / T;
  EXPECT_NEAR(g * k * std::tanh(k * d), w * w, 1e-12 * w * w);
  EXPECT_NEAR(k, 1.479, 0.0005);
  EXPECT_NEAR(k * d, 0.503, 0.0005);
  EXPECT_NEAR(2 * std::numbers::pi / k, 4.247, 0.001);
  EXPECT_NEAR(sph::piston_transfer(k * d), 0.502, 0.0005);
  EXPECT_NEAR(0.105 / sph::piston_transfer(k * d), 0.209, 0.0005);
  // limits: shallow water H/S -> kd, deep water -> 2
  EXPECT_NEAR(sph::piston_transfer(1e-3) / 1e-3, 1.0, 1e-3);
  EXPECT_NEAR(sph::piston_transfer(20.0), 2.0, 1e-12);
  // deep water: k = w^2 / g
  EXPECT_NEAR(sph::wavenumber(1.0, 50.0, g), std::pow(2 * std::numbers::pi, 2) / g, 1e-9);
  // group velocity: half the phase speed in deep water, all of sqrt(g d) in shallow water,
  // and at SF05's kd = 0.503 c_g = (w/k) (1 + 2kd / sinh 2kd) / 2 = 1.623 m/s (c = 1.755 m/s)
  EXPECT_NEAR(sph::group_velocity(1.0, 50.0, g), 0.5 * g / (2 * std::numbers::pi), 1e-9);
  EXPECT_NEAR(sph::group_velocity(200.0, 0.1, g) / std::sqrt(g * 0.1), 1.0, 1e-4);
  EXPECT_NEAR(sph::group_velocity(T, d, g), 1.623, 0.001);
}

TEST(Wavemaker, MadsenSecondOrderAndTheRamp) {
  const double g = 9.81, T = 2.42, d = 0.34, H = 0.105;
  const double k = sph::wavenumber(T, d, g), kd = k * d, m1 = sph::piston_transfer(kd);
  // Madsen (1971): H^2 / (32 d) (3 cosh kd / sinh^3 kd - 2 / m1), by hand: 0.019758 m
  EXPECT_NEAR(sph::madsen_second_order_amplitude(H, k, d), H * H / (32 * d) * (3 * std::cosh(kd) / std::pow(std::sinh(kd), 3) - 2 / m1), 1e-15);
  EXPECT_NEAR(sph::madsen_second_order_amplitude(H, k, d), 0.019758, 1e-6);
  const sph::PistonMotion m = sph::PistonMotion::make(T, H, d, g, true, 2.0);
  EXPECT_NEAR(m.components[0].amplitude, 0.5 * 0.209028, 1e-6);
  EXPECT_DOUBLE_EQ(m.position(0.0), 0.0);
  EXPECT_DOUBLE_EQ(m.velocity(0.0), 0.0);
  const double w = 2 * std::numbers::pi / T;
  for (double t : {5.0, 7.3, 11.9}) {  // after the ramp: the full motion
    EXPECT_NEAR(m.position(t), m.components[0].amplitude * std::sin(w * t) + m.components[1].amplitude * std::sin(2 * w * t), 1e-15);
    EXPECT_NEAR(m.velocity(t), m.components[0].amplitude * w * std::cos(w * t) + 2 * m.components[1].amplitude * w * std::cos(2 * w * t), 1e-14);
  }
  // U = dX/dt everywhere, ramp included, and both continuous at the ramp's end
  for (double t = 0.05; t < 8.0; t += 0.137) {
    const double e = 1e-6, fd = (m.position(t + e) - m.position(t - e)) / (2 * e);
    EXPECT_NEAR(m.velocity(t), fd, 1e-7) << t;
  }
  EXPECT_NEAR(m.position(4.84 - 1e-9), m.position(4.84 + 1e-9), 1e-8);
  EXPECT_NEAR(m.max_excursion(), 0.5 * 0.209028 + 0.019758, 1e-5);
  EXPECT_EQ(sph::PistonMotion::make(T, H, d, g, false, 2.0).components[1].amplitude, 0.0);
}

namespace {
const char* small_flume = R"(
[geometry]
tank_length = 2.0
tank_height = 0.3
bed = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.05]]
[[geometry.fluid]]
x = [0.0, 2.0]
z = [0.0, 0.15]
[sph]
dx = 0.02
viscosity = "laminar+sps"
[wavemaker]
period = 1.0
height = 0.03
ramp_periods = 0.5
[time]
t_end = 0.5
)";

// A 0.3 m square lattice of fluid at spacing dx in simple shear u = gamma z, with laminar + SPS.
struct ShearLattice {
  sph::SolverConfig cfg;
  sph::Particles P;
  grid::CellList cells{{-0.1, -0.1, 0.4, 0.4}, 0.1};
  ShearLattice(double dx, double gamma) {
    cfg.dx = dx;
    cfg.h = dx / 0.77;
    cfg.viscosity = sph::ViscosityType::laminar_sps;
    for (double z = 0.005; z < 0.3; z += dx)
      for (double x = 0.005; x < 0.3; x += dx) {
        P.add(sph::Kind::fluid, x, z, 1000 * dx * dx, 1000);
        P.u.back() = gamma * z;
      }
    cells = grid::CellList({-0.1, -0.1, 0.4, 0.4}, 2 * cfg.h);
    std::vector<std::uint8_t> skip;
    std::vector<int> order;
    sph::sort_by_cell(P, cells, skip, order);  // the scheme's pair loop needs cell order
  }
};
}  // namespace

// The paddle in a run: its particles sit exactly at rest_x + X(t) with U(t); the bed runs on
// behind it; fixed walls stay put; no fluid gets behind the paddle.
TEST(Wavemaker, PaddleParticlesFollowTheMotion) {
  const cases::CaseConfig c = cases::load_case(surfsph::testing::write_case("small_flume", small_flume));
  ASSERT_TRUE(c.wavemaker.enabled);
  EXPECT_NEAR(c.wavemaker.depth, 0.15, 1e-12);
  EXPECT_NEAR(c.wavemaker.stroke * sph::piston_transfer(sph::wavenumber(1.0, 0.15, 9.81) * 0.15), 0.03, 1e-12);
  cases::Scene scene = cases::build_scene(c);
  std::size_t paddle = 0, behind = 0;
  for (std::size_t a = 0; a < scene.particles.size(); ++a) {
    paddle += scene.particles.moving[a];
    behind += scene.particles.kind[a] == sph::Kind::wall && !scene.particles.moving[a] && scene.particles.x[a] < -c.geometry.paddle_reach;
  }
  EXPECT_EQ(paddle, 2u * 17u);  // two layers from the bed to 2 dx above the tank top (0.3 m at dx = 0.02)
  EXPECT_GT(behind, 0u);         // the bed continues behind the paddle's farthest retreat
  const sph::Particles start = scene.particles;
  sph::Simulation sim(c.solver, std::move(scene.particles), scene.box);
  const auto& w = c.wavemaker;
  const sph::PistonMotion m = sph::PistonMotion::make(w.period, w.height, w.depth, 9.81, w.second_order, w.ramp_periods);
  sim.set_paddle(m);
  double min_gap = 1e9, max_stroke = 0;
  while (sim.time() < 0.5) {
    sim.step();
    const sph::Particles& P = sim.particles();
    double x_paddle = -1e9, x_fluid = 1e9;
    for (std::size_t a = 0; a < P.size(); ++a) {
      if (P.moving[a]) {
        ASSERT_NEAR(P.x[a], P.rest_x[a] + m.position(sim.time()), 1e-12);
        ASSERT_NEAR(P.u[a], m.velocity(sim.time()), 1e-12);
        x_paddle = std::max(x_paddle, P.x[a]);
        max_stroke = std::max(max_stroke, std::abs(P.x[a] - P.rest_x[a]));
      }
      if (P.kind[a] == sph::Kind::fluid) x_fluid = std::min(x_fluid, P.x[a]);
    }
    min_gap = std::min(min_gap, x_fluid - x_paddle);
  }
  EXPECT_GT(min_gap, 0.0) << "fluid got behind the paddle";
  EXPECT_GT(max_stroke, 0.005);  // the paddle really moved
  // fixed walls did not move (ids are stable across re-sorting)
  const sph::Particles& P = sim.particles();
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::wall && !P.moving[a]) {
      const std::uint32_t i = P.id[a];
      ASSERT_EQ(P.x[a], start.x[i]);
      ASSERT_EQ(P.z[a], start.z[i]);
    }
  EXPECT_EQ(sim.diagnostics().lost, 0u);
}

// SPS (SPEC §2): simple shear u = gamma z has |S| = gamma, nu_t = (C_s dx)^2 gamma,
// tau_xz/rho = nu_t gamma, tau_xx/rho = tau_zz/rho = -(2/3) C_I dx^2 gamma^2.
TEST(Sps, SimpleShearStressAndEddyViscosity) {
  const double dx = 0.01, cs = 0.12, ci = 0.0066, gamma = 3.0;
  const sph::SpsDalrympleRogers2006 sps{std::pow(cs * dx, 2), ci * dx * dx};
  double txx, txz, tzz, nu_t;
  sps.stress(0.0, gamma, 0.0, 0.0, txx, txz, tzz, nu_t);
  EXPECT_NEAR(nu_t, std::pow(cs * dx, 2) * gamma, 1e-18);
  EXPECT_NEAR(txz, nu_t * gamma, 1e-18);
  EXPECT_NEAR(txx, -(2.0 / 3.0) * ci * dx * dx * gamma * gamma, 1e-18);
  EXPECT_NEAR(tzz, txx, 1e-18);
  // the scheme's own gradient on a lattice in shear: nu_t within the lattice moment of
  // the Wendland gradient (3.3 %, see sph/vorticity_bonet_lok1999.hpp)
  ShearLattice L(dx, gamma);
  sph::SolverConfig& cfg = L.cfg;
  sph::Particles& P = L.P;
  grid::CellList& cells = L.cells;
  auto scheme = sph::make_scheme(cfg);
  sph::Rates R;
  scheme->evaluate(P, cells, R);
  ASSERT_NE(scheme->eddy_viscosity(), nullptr);
  for (std::size_t a = 0; a < P.size(); ++a)
    if (std::abs(P.x[a] - 0.15) < 0.1 && std::abs(P.z[a] - 0.15) < 0.1) {
      EXPECT_NEAR((*scheme->eddy_viscosity())[a] / (std::pow(cs * dx, 2) * gamma), 1.0, 0.04);
    }
  // and a scheme without SPS has none
  cfg.viscosity = sph::ViscosityType::laminar;
  EXPECT_EQ(sph::make_scheme(cfg)->eddy_viscosity(), nullptr);
}

// The SPS stress lags one force evaluation (as in DualSPHysics): an evaluation uses the
// stress the previous one left in the particles and leaves its own. A first evaluation (no
// stress yet) computes it from its own state, so evaluating one state twice gives the same
// rates bit for bit; after the shear doubles, the next evaluation still uses the old stress
// and leaves four times its tau_xz.
TEST(Sps, StressLagsOneEvaluation) {
  const double dx = 0.01, cs = 0.12, gamma = 3.0;
  ShearLattice L(dx, gamma);
  sph::SolverConfig& cfg = L.cfg;
  sph::Particles& P = L.P;
  grid::CellList& cells = L.cells;
  auto scheme = sph::make_scheme(cfg);
  auto interior = [&](std::size_t a) { return std::abs(P.x[a] - 0.15) < 0.1 && std::abs(P.z[a] - 0.15) < 0.1; };
  const double txz_exact = std::pow(cs * dx * gamma, 2);  // nu_t gamma
  sph::Rates R1, R2, R3, R4;
  EXPECT_TRUE(P.tau_xz.empty());
  scheme->evaluate(P, cells, R1);
  sph::adopt_lagged(P, R1);
  ASSERT_EQ(P.tau_xz.size(), P.size());
  for (std::size_t a = 0; a < P.size(); ++a)
    if (interior(a)) {
      EXPECT_NEAR(P.tau_xz[a] / txz_exact, 1.0, 0.07) << a;
    }
  scheme->evaluate(P, cells, R2);  // the same state, now with the stored stress
  EXPECT_EQ(R1.ax, R2.ax);
  EXPECT_EQ(R1.az, R2.az);
  EXPECT_EQ(R1.drho, R2.drho);
  sph::adopt_lagged(P, R2);
  for (double& u : P.u) u *= 2.0;
  const std::vector<double> tau_before = P.tau_xz;
  scheme->evaluate(P, cells, R3);  // uses tau_before
  sph::adopt_lagged(P, R3);
  for (std::size_t a = 0; a < P.size(); ++a)
    if (interior(a)) {
      EXPECT_NEAR(P.tau_xz[a] / (4.0 * txz_exact), 1.0, 0.07) << a;
    }
  sph::Particles fresh = P;
  fresh.tau_xx.clear(); fresh.tau_xz.clear(); fresh.tau_zz.clear();
  scheme->evaluate(fresh, cells, R4);  // the stress of the doubled shear itself
  double differ = 0, scale = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    differ = std::max(differ, std::abs(R3.ax[a] - R4.ax[a]));
    scale = std::max(scale, std::abs(R4.ax[a]));
  }
  EXPECT_GT(differ, 1e-6 * scale) << "the lagged stress was not used";
}

// The pair loop (SIMD over each particle's neighbour list) on the flume's scheme with XSPH:
// evaluated on the cell list of the start of a step after every particle moved by up to
// half the skin, it gives the rates of a list built afresh on the moved particles (a
// different order, so to round-off only). Fewer particles than one SIMD block work too.
TEST(PairLoop, StepStartListAfterMovingWithinTheSkinGivesFreshListRates) {
  std::string text = small_flume;
  text.replace(text.find("viscosity = \"laminar+sps\""), 25,
               "viscosity = \"laminar+sps\"\ndensity = \"fourtakas2019\"\nxsph_epsilon = 0.5");
  const cases::CaseConfig c = cases::load_case(surfsph::testing::write_case("pair_loop_flume", text));
  cases::Scene scene = cases::build_scene(c);
  auto scheme = sph::make_scheme(c.solver);
  const double skin = 0.1 * c.solver.h;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  sph::Particles P = scene.particles;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::fluid) { P.u[a] = 0.2 * unit(rng); P.w[a] = 0.2 * unit(rng); }
  grid::CellList step_start(scene.box, 0.5 * (scheme->support() + skin), 2), fresh = step_start;
  std::vector<std::uint8_t> skip;
  std::vector<int> order;
  sph::sort_by_cell(P, step_start, skip, order);
  for (std::size_t a = 0; a < P.size(); ++a) {  // |displacement| <= skin / 2
    P.x[a] += 0.35 * skin * unit(rng);
    P.z[a] += 0.35 * skin * unit(rng);
  }
  sph::Particles Q = P;
  sph::sort_by_cell(Q, fresh, skip, order);
  ASSERT_NE(P.id, Q.id);  // the moved particles changed cells: a different order
  sph::Rates R1, R2;
  scheme->evaluate(P, step_start, R1);
  scheme->evaluate(Q, fresh, R2);
  std::vector<std::size_t> where(P.size());
  for (std::size_t i = 0; i < Q.size(); ++i) where[Q.id[i]] = i;
  double scale_a = 0, scale_d = 0, scale_x = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    scale_a = std::max(scale_a, std::hypot(R1.ax[a], R1.az[a]));
    scale_d = std::max(scale_d, std::abs(R1.drho[a]));
    scale_x = std::max(scale_x, std::hypot(R1.xu[a], R1.xw[a]));
  }
  ASSERT_GT(scale_x, 0.0);
  for (std::size_t a = 0; a < P.size(); ++a) {
    const std::size_t b = where[P.id[a]];
    ASSERT_NEAR(R1.ax[a], R2.ax[b], 1e-11 * scale_a) << a;
    ASSERT_NEAR(R1.az[a], R2.az[b], 1e-11 * scale_a) << a;
    ASSERT_NEAR(R1.drho[a], R2.drho[b], 1e-11 * scale_d) << a;
    ASSERT_NEAR(R1.xu[a], R2.xu[b], 1e-11 * scale_x) << a;
    ASSERT_NEAR(R1.tau_xz[a], R2.tau_xz[b], 1e-9 * (std::abs(R1.tau_xz[a]) + 1e-12)) << a;
  }

  // three fluid particles (fewer than one SIMD block), two of them approaching each other
  // along x: continuity and pressure act pairwise, equal and opposite
  sph::Particles T;
  const double dx = c.solver.dx;
  T.add(sph::Kind::fluid, 0.5, 0.1, 1000 * dx * dx, 1001);
  T.add(sph::Kind::fluid, 0.5 + 0.8 * dx, 0.1, 1000 * dx * dx, 1001);
  T.add(sph::Kind::fluid, 1.5, 0.1, 1000 * dx * dx, 1000);  // far from both
  T.u = {0.1, -0.1, 0.0};
  grid::CellList small(scene.box, 0.5 * (scheme->support() + skin), 2);
  sph::sort_by_cell(T, small, skip, order);
  sph::Rates RT;
  scheme->evaluate(T, small, RT);
  std::size_t left = 0, right = 0, far = 0;
  for (std::size_t a = 0; a < 3; ++a) (T.id[a] == 0 ? left : T.id[a] == 1 ? right : far) = a;
  EXPECT_GT(RT.drho[left], 0.0);  // approaching: compressing
  EXPECT_DOUBLE_EQ(RT.drho[left], RT.drho[right]);
  EXPECT_NEAR(RT.ax[left], -RT.ax[right], 1e-12 * std::abs(RT.ax[left]));
  EXPECT_EQ(RT.drho[far], 0.0);
  EXPECT_EQ(RT.ax[far], 0.0);
}
