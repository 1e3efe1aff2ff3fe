// Boundary treatments: mDBC's wall densities against a linear density field they must
// reproduce exactly, still water on mDBC walls, and the gap after the dam break's impact;
// repulsive walls holding still water where it starts, and their dam-break front.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <limits>
#include <cstdio>
#include <utility>

#include "analysis/series.hpp"
#include "app/case_run.hpp"
#include "cases/geometry.hpp"
#include "coupling/pressure_probes.hpp"
#include "sph/boundary_repulsive_monaghan_kos1999.hpp"
#include "sph/eos_tait.hpp"
#include "sph/scheme.hpp"
#include "sph/simulation.hpp"
#include "sph/wall_containment.hpp"
#include "testing.hpp"

using namespace surfsph;

namespace {

// Still water `depth` deep in a 0.6 m tank, 10 mm, Wendland, Fourtakas diffusion, c0 = 10 sqrt(g d);
// `sets` as `surfsph run --set`.
cases::CaseConfig tank_case(const std::string& name, const std::string& wall, double depth,
                            const std::vector<std::string>& sets = {}) {
  const std::string toml = "[geometry]\ntank_length = 0.6\ntank_height = 0.5\n[[geometry.fluid]]\nx = [0.0, 0.6]\nz = [0.0, " +
                           std::to_string(depth) + "]\n[fluid]\nc0_coefficient = 10.0\n[sph]\ndx = 0.01\nkernel = \"wendland\"\ndensity = \"fourtakas2019\"\n" +
                           "[boundary]\ntype = \"" + wall + "\"\n[time]\nt_end = 1.0\n";
  return cases::load_case(surfsph::testing::write_case(name, toml), sets);
}

}  // namespace

// A first-order consistent extrapolation is exact for a linear field whatever the
// neighbours' layout, a support cut by the walls included: every wall particle whose ghost
// node lies in the water, clear of its surface (both layers, the side walls and the corners,
// whose ghosts are mirrored through the corner point), must get rho(r_a) of the field to
// round-off.
TEST(Mdbc, WallDensityIsTheLinearExtrapolationOfTheFluids) {
  const cases::CaseConfig c = tank_case("mdbc_linear", "mdbc", 0.3);
  cases::Scene scene = cases::build_scene(c);
  sph::Particles& P = scene.particles;
  const double rho0 = c.solver.rho0;
  auto field = [&](double x, double z) { return rho0 * (1.02 + 0.03 * x - 0.05 * z); };  // > rho0 in the tank and its walls
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::fluid) continue;
    P.rho[a] = field(P.x[a], P.z[a]);
    P.m[a] = P.rho[a] * c.solver.dx * c.solver.dx;
  }
  auto scheme = sph::make_scheme(c.solver);
  grid::CellList cells(scene.box, 0.5 * scheme->support() * 1.05, 2);
  std::vector<std::uint8_t> skip;
  std::vector<int> order;
  sph::sort_by_cell(P, cells, skip, order);
  scheme->prepare_walls(P, cells);

  const double support = scheme->support();
  int checked = 0, corners = 0, second_layer = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::wall) continue;
    const double gx = P.x[a] + P.nx[a], gz = P.z[a] + P.nz[a];
    if (!(gz > 0 && gz < 0.3 - support && gx > 0 && gx < 0.6)) continue;  // a ghost in the water, clear of its surface
    EXPECT_NEAR(P.rho[a], field(P.x[a], P.z[a]), 1e-9 * rho0) << "wall particle at " << P.x[a] << ", " << P.z[a];
    corners += (P.x[a] < 0 || P.x[a] > 0.6) && P.z[a] < 0;
    second_layer += std::abs(P.nx[a]) + std::abs(P.nz[a]) > 2.5 * c.solver.dx;
    ++checked;
  }
  EXPECT_GT(checked, 150);
  EXPECT_GT(second_layer, 60);
  EXPECT_EQ(corners, 8);  // 2 x 2 particles beyond each bottom corner, mirrored through the corner point
  // a dry wall (its ghost in the air above the water) reads rho0
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == sph::Kind::wall && P.z[a] + P.nz[a] > 0.3 + support) {
      EXPECT_EQ(P.rho[a], rho0);
    }
}

// Still water on mDBC walls (cases/still_tank.toml with mDBC and the density diffusion it
// needs, 2 s after the case's settling, as StillTank.StaysStillShortVersion): the still-tank criteria of issue 2, and the bed's
// wall particles at the hydrostatic pressure of their own depth, which mDBC's extrapolation
// gives them (dynamic walls take whatever pressure holds the fluid up).
// A fluid particle behind an mDBC wall's surface (half-way from a wall particle b to its ghost
// node r_b + n_b) goes back onto it and keeps only the velocity, relative to the wall's, that
// leaves the wall; one in front of the surface is untouched.
TEST(WallContainment, PutsFluidBehindTheSurfaceBackOnIt) {
  const double dx = 0.01;
  double x = 0.3 * dx, z = -0.2 * dx, u = 1.0, w = -2.0;  // under a flat bed's surface z = 0
  EXPECT_TRUE(sph::WallContainment::apply(x, z, u, w, 0.0, -0.5 * dx, 0.0, dx, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(x, 0.3 * dx);
  EXPECT_NEAR(z, 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(u, 1.0);
  EXPECT_DOUBLE_EQ(w, 0.0);
  // the same from a fourth-layer particle (3.5 dx under the surface, its ghost 3.5 dx above)
  x = 0.3 * dx, z = -0.2 * dx, u = 1.0, w = -2.0;
  EXPECT_TRUE(sph::WallContainment::apply(x, z, u, w, 0.2 * dx, -3.5 * dx, 0.0, 7.0 * dx, 0.0, 0.0));
  EXPECT_NEAR(z, 0.0, 1e-17);
  EXPECT_DOUBLE_EQ(w, 0.0);
  x = 0.0, z = 0.1 * dx, u = 0.0, w = -2.0;  // in front: untouched
  EXPECT_FALSE(sph::WallContainment::apply(x, z, u, w, 0.0, -0.5 * dx, 0.0, dx, 0.0, 0.0));
  EXPECT_EQ(z, 0.1 * dx);
  EXPECT_EQ(w, -2.0);
  // a paddle at x = 0 moving at 0.3 m/s: a particle behind it slower than the paddle takes its
  // normal speed; one leaving it faster keeps its own
  x = -0.1 * dx, z = 0.1, u = 0.1, w = 0.05;
  EXPECT_TRUE(sph::WallContainment::apply(x, z, u, w, -0.5 * dx, 0.1, dx, 0.0, 0.3, 0.0));
  EXPECT_NEAR(x, 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(u, 0.3);
  EXPECT_DOUBLE_EQ(w, 0.05);
  x = -0.1 * dx, z = 0.1, u = 0.5, w = 0.0;
  EXPECT_TRUE(sph::WallContainment::apply(x, z, u, w, -0.5 * dx, 0.1, dx, 0.0, 0.3, 0.0));
  EXPECT_DOUBLE_EQ(u, 0.5);
  // a 1:20 slope: the correction is along its normal, and leaves the tangential velocity
  const double nx = -1.0 / std::sqrt(401.0), nz = 20.0 / std::sqrt(401.0);
  x = 5.0, z = 0.0, u = 1.0, w = -1.0;
  const double xb = 5.0 - 0.5 * dx * nx, zb = 0.01 - 0.5 * dx * nz;  // b's surface point: (5, 0.01)
  const double ut = u * nz - w * nx;                                  // the tangential speed before
  EXPECT_TRUE(sph::WallContainment::apply(x, z, u, w, xb, zb, dx * nx, dx * nz, 0.0, 0.0));
  EXPECT_NEAR((x - 5.0) * nx + (z - 0.01) * nz, 0.0, 1e-15);
  EXPECT_NEAR(u * nx + w * nz, 0.0, 1e-15);
  EXPECT_NEAR(u * nz - w * nx, ut, 1e-15);
}

TEST(Mdbc, StillTankStaysStillWithHydrostaticWalls) {
  cases::CaseConfig c = surfsph::testing::load_project_case("still_tank.toml");
  c.solver.wall = sph::WallType::mdbc;
  c.solver.keep_fluid_out = true;  // as for case files with mdbc: still water never needs it
  c.solver.density = sph::DensityTreatment::fourtakas2019;
  c.t_end = 2.0;
  c.output.diagnostics_interval = 0.01;
  c.output.particles = false;
  app::CaseRun run(c, {.threads = 2, .progress = false});
  const app::RunResult r = run.run();
  const double d = c.geometry.fluid.front().z1, g = c.solver.g, rho0 = c.solver.rho0;
  double p_err = 0, u_max = 0;
  for (const auto& row : r.diagnostics) {
    p_err = std::max(p_err, std::abs(row.p_bed / (rho0 * g * d) - 1.0));
    u_max = std::max(u_max, row.d.u_max);
    EXPECT_EQ(row.outside_tank, 0u) << "t = " << row.t;
  }
  EXPECT_LT(p_err, 0.02);
  EXPECT_LT(u_max, 0.02 * std::sqrt(g * d));
  const std::size_t n = r.diagnostics.size();
  double k1 = 0, k2 = 0;
  for (std::size_t i = 0; i < n; ++i) (i < n / 2 ? k1 : k2) += r.diagnostics[i].d.kinetic;
  EXPECT_LE(k2 / (n - n / 2), k1 / (n / 2));
  EXPECT_EQ(r.lost, 0u);

  const sph::Particles& P = run.simulation().particles();
  const sph::TaitEos eos(rho0, c.solver.c0, c.solver.gamma);
  const double dx = c.solver.dx, L = c.geometry.tank_length;
  int bed = 0;
  double worst = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] != sph::Kind::wall || P.x[a] < 0.2 * L || P.x[a] > 0.8 * L || P.z[a] > 0 || P.z[a] < -dx) continue;
    worst = std::max(worst, std::abs(eos.pressure(P.rho[a]) / (rho0 * g * (d - P.z[a])) - 1.0));
    ++bed;
  }
  std::printf("  mDBC still tank: bed pressure error %.2f %%, max speed %.2f %% of sqrt(g d), bed walls' pressure within %.2f %% of hydrostatic\n",
              100 * p_err, 100 * u_max / std::sqrt(g * d), 100 * worst);
  EXPECT_GE(bed, 50);
  EXPECT_LT(worst, 0.03);
  EXPECT_EQ(run.simulation().put_back_from_walls(), 0);
}

// The dam break's impact on the downstream wall (10 mm, to t = 0.8 s, T = 4.6): dynamic
// walls hold the water 1.4 dx off the wall and the bed afterwards, on wall particles at 18
// times its pressure; mDBC walls let it lie on them at the lattice's dx/2.
TEST(Mdbc, NoGapBetweenWaterAndWallAfterTheDamBreakImpact) {
  auto gaps = [](sph::WallType wall) {
    cases::CaseConfig c = surfsph::testing::load_project_case("dambreak_lobovsky.toml");
    c.solver.wall = wall;
    c.solver.density = sph::DensityTreatment::fourtakas2019;
    c.output.particles = false;
    c.coupling.grid.enabled = false;
    app::CaseRun run(c, {.threads = 2, .progress = false});
    run.run();
    const sph::Particles& P = run.simulation().particles();
    const double L = c.geometry.tank_length, dx = c.solver.dx;
    // the first fluid column at the wall (z in 2-10 cm) and the first row on the bed (x 1.2-1.5 m)
    double x_max = -1, z_min = 1;
    for (std::size_t a = 0; a < P.size(); ++a) {
      if (P.kind[a] != sph::Kind::fluid) continue;
      if (P.z[a] > 0.02 && P.z[a] < 0.1) x_max = std::max(x_max, P.x[a]);
      if (P.x[a] > 1.2 && P.x[a] < 1.5) z_min = std::min(z_min, P.z[a]);
    }
    double sx = 0, sz = 0;
    int nx = 0, nz = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
      if (P.kind[a] != sph::Kind::fluid) continue;
      if (P.z[a] > 0.02 && P.z[a] < 0.1 && P.x[a] > x_max - 0.5 * dx) sx += L - P.x[a], ++nx;
      if (P.x[a] > 1.2 && P.x[a] < 1.5 && P.z[a] < z_min + 0.5 * dx) sz += P.z[a], ++nz;
    }
    return std::pair{sx / nx / dx, sz / nz / dx};
  };
  const auto [wall_dyn, bed_dyn] = gaps(sph::WallType::dynamic);
  const auto [wall_mdbc, bed_mdbc] = gaps(sph::WallType::mdbc);
  std::printf("  after the impact, in dx: dynamic walls: wall gap %.2f, bed gap %.2f; mDBC: %.2f, %.2f\n", wall_dyn, bed_dyn, wall_mdbc,
              bed_mdbc);
  EXPECT_GT(wall_dyn, 1.2);  // the gap this treatment removes (so the check below can fail)
  EXPECT_GT(bed_dyn, 1.2);
  EXPECT_LT(wall_mdbc, 0.7);
  EXPECT_LT(bed_mdbc, 0.7);
}

// Repulsive walls hold still water where it starts: the bed row of a hydrostatic column as
// deep as the reference depth, at dx/2 above the wall line, feels no net force at t = 0,
// whatever the sound speed (Monaghan & Kos's A = 0.01 c^2/h pushed it up at 143 g with
// c0 = 20 sqrt(g d), 36 g with 10 sqrt(g d): sph/boundary_repulsive_monaghan_kos1999.hpp).
// What is left is the water's compressibility, which κ (from a lattice of volume dx^2 at
// one pressure) leaves out: at c0 = 10 sqrt(g d) the density rises 1 % over the depth, and
// the same lattice sum done by hand with the Tait densities gives 0.18 g (0.00 g at 20).
// The same holds for the inverse-power resting profile (its A is set by R_n(q0) alike).
TEST(Repulsive, BedRowOfStillWaterStartsInEquilibrium) {
  for (const int power : {0, 4})
  for (const auto& [c0_coefficient, limit] : {std::pair{10.0, 0.25}, std::pair{20.0, 0.05}}) {
    cases::CaseConfig c = tank_case("repulsive_rest", "repulsive", 0.3);
    c.solver.repulsive_power = power;
    c.solver.c0 = c0_coefficient * std::sqrt(c.solver.g * 0.3);
    ASSERT_DOUBLE_EQ(c.solver.depth, 0.3);
    cases::Scene scene = cases::build_scene(c);
    sph::Particles& P = scene.particles;
    auto scheme = sph::make_scheme(c.solver);
    grid::CellList cells(scene.box, 0.5 * scheme->support() * 1.05, 2);
    std::vector<std::uint8_t> skip;
    std::vector<int> order;
    sph::sort_by_cell(P, cells, skip, order);
    sph::Rates R;
    R.resize(P.size());
    scheme->evaluate(P, cells, R);
    const double dx = c.solver.dx, g = c.solver.g;
    int n = 0;
    double worst = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
      if (P.kind[a] != sph::Kind::fluid || P.z[a] > dx || P.x[a] < 3 * dx || P.x[a] > 0.6 - 3 * dx) continue;
      worst = std::max(worst, std::abs(R.az[a]));
      ++n;
    }
    std::printf("  resting profile %s, c0 = %.0f sqrt(g d): bed row's largest |a_z| %.3f g\n", power ? "q^-4 - 1" : "R-hat",
                c0_coefficient, worst / g);
    EXPECT_GE(n, 50);
    EXPECT_LT(worst, limit * g);
  }
}

// The walls' spring energy (counted in the energy total) is the potential of their resting
// push: beside a straight line of wall particles, at rest (no approach term), minus its
// gradient along the normal is the push summed over the line, and along the wall it is zero
// (the P(xi) sum to one); it vanishes at the push's reach 2h and grows towards the wall.
// For both resting profiles, Monaghan & Kos's R-hat and the inverse power q^-4 - 1.
TEST(Repulsive, SpringEnergyIsThePotentialOfTheRestingPush) {
  for (const int power : {0, 4}) {
    SCOPED_TRACE(power ? "q^-4 - 1" : "R-hat");
    cases::CaseConfig c = tank_case("repulsive_potential", "repulsive", 0.3);
    c.solver.repulsive_power = power;
    const sph::BoundaryRepulsiveMonaghanKos1999 walls = sph::repulsive_walls(c.solver);
    const double db = c.solver.wall_spacing, h = c.solver.h;
    auto sums = [&](double x, double z) {  // potential and normal push of the line z = 0, x_b = k db
      double phi = 0, push = 0;
      const sph::Self s{0, x, z, 0.0, 0.0, c.solver.rho0, 0.0, 0.0, c.solver.c0, 1.0 / c.solver.rho0};
      for (int k = -200; k <= 200; ++k) {
        phi += walls.potential(x - k * db, z, 0.0, 1.0);
        push += walls.push(s, x - k * db, z, 0.0, 1.0);
      }
      return std::pair{phi, push};
    };
    const double d = 1e-6 * h;
    double last = std::numeric_limits<double>::infinity();
    for (double q : {0.05, 0.1, 0.2, 0.25, 0.4, 0.6, 0.8, 0.95}) {
      const double z = 2 * h * q;
      for (double x : {0.0, 0.3 * db, 0.5 * db}) {
        const auto [phi, push] = sums(x, z);
        const double dphi_dz = (sums(x, z + d).first - sums(x, z - d).first) / (2 * d);
        const double dphi_dx = (sums(x + d, z).first - sums(x - d, z).first) / (2 * d);
        EXPECT_NEAR(-dphi_dz, push, 1e-6 * push) << "q " << q << " x " << x;
        EXPECT_NEAR(dphi_dx, 0.0, 1e-6 * push) << "q " << q << " x " << x;
        if (x == 0.0) {
          EXPECT_LT(phi, last) << "q " << q;
          last = phi;
        }
      }
    }
    // continuous at the reach (the integral runs to 2h): just inside it, (1 - q)^2 / 2 of scale
    EXPECT_EQ(sums(0.3 * db, 2 * h).first, 0.0);
    EXPECT_GT(sums(0.3 * db, 1.998 * h).first, 0.0);
    EXPECT_LT(sums(0.3 * db, 1.998 * h).first, 1e-5 * sums(0.3 * db, 0.1 * h).first);
  }
}

// The dam break on repulsive walls (10 mm, the case's c0 = 20 sqrt(gH), to T = 2.57): the
// front against Lobovsky et al.'s within what dynamic walls give (DamBreak.LobovskyFrontAt-
// TenMillimetres: 0.075 +- 0.02); with MK's c0-scaled strength the column sprang off the bed
// and the front was 0.32 off (and the energy rose 21 %). With the walls' spring energy in the
// total the energy falls (measured -2.9 %: the artificial viscosity and the approach term
// take energy, nothing gives it); without it, it read +0.7 %.
TEST(Repulsive, DamBreakFrontAtTenMillimetres) {
  cases::CaseConfig c = surfsph::testing::load_project_case("dambreak_lobovsky.toml");
  c.solver.wall = sph::WallType::repulsive;
  c.t_end = 0.45;
  c.output.particles = false;
  c.coupling.grid.enabled = false;
  app::CaseRun run(c, {.threads = 2, .progress = false});
  const app::RunResult r = run.run();
  const analysis::Misfit m = surfsph::testing::lobovsky_front(c, r.front).misfit;
  std::printf("  repulsive walls: front RMS %.4f, energy drift %.4f\n", m.rms, r.energy_drift);
  EXPECT_GT(m.points, 100u);
  EXPECT_LT(m.rms, 0.075);
  EXPECT_LT(r.energy_drift, 0.0);
  EXPECT_GT(r.energy_drift, -0.06);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_EQ(r.outside_tank_max, 0u);
}

// The impact on the downstream wall with the inverse-power resting profile (n = 4), Fourtakas
// diffusion, 7.5 mm, the case's c0 = 20 sqrt(gH): each raw peak of the wall-load probes at
// the sensors 1-3 (3, 15, 30 mm) over T in [2.2, 3.5] within 50 % of Lobovsky et al.'s
// medians 2.66 / 1.87 / 1.45 rho g H (measured 3.65 / 2.02 / 1.42; the report's rep_pow4
// rows). With Monaghan & Kos's R-hat the surge floats on the push and meets the wall 12-15
// mm up: P2 then reads 4.4 at 7.5 mm (the report's repulsive row; 4.3 at 5 mm with the same
// diffusion), and it is the peak this test would fail on. The front stays within what
// dynamic walls give (0.078 at 7.5 mm; measured 0.076) and nothing is lost.
TEST(Repulsive, InversePowerImpactPeaksWithinHalfOfTheMeasuredAtSevenAndAHalfMillimetres) {
  cases::CaseConfig c = surfsph::testing::load_project_case(
      "dambreak_lobovsky.toml", {"sph.dx=0.0075", "sph.density=\"fourtakas2019\"", "boundary.type=\"repulsive\"",
                                 "boundary.repulsive_profile=\"inverse_power\"", "boundary.repulsive_power=4", "time.t_end=0.62",
                                 "time.output_interval=0.62", "output.particles=false"});
  c.coupling.grid.enabled = false;
  ASSERT_EQ(c.solver.repulsive_power, 4);
  app::CaseRun run(c, {.threads = 2, .progress = false});
  const app::RunResult r = run.run();
  const double H = 0.3, g = c.solver.g, T_scale = std::sqrt(g / H);
  ASSERT_EQ(r.pressure.size(), 4u);
  const double measured[3] = {2.66, 1.87, 1.45};
  for (int k = 0; k < 3; ++k) {
    const analysis::Peak p = analysis::peak(analysis::rescaled(r.pressure[k], T_scale, 0.0, c.solver.rho0 * g * H), 2.2, 3.5);
    std::printf("  P%d: raw peak %.2f rho g H at T = %.3f (measured median %.2f)\n", k + 1, p.y, p.t, measured[k]);
    EXPECT_GT(p.y, 0.5 * measured[k]) << "P" << k + 1;
    EXPECT_LT(p.y, 1.5 * measured[k]) << "P" << k + 1;
    EXPECT_GT(p.t, 2.4) << "P" << k + 1;  // the first contact, not an earlier splash
    EXPECT_LT(p.t, 3.0) << "P" << k + 1;
  }
  const analysis::Misfit m = surfsph::testing::lobovsky_front(c, r.front).misfit;
  std::printf("  front RMS %.4f\n", m.rms);
  EXPECT_LT(m.rms, 0.095);
  EXPECT_EQ(r.lost, 0u);
}

// A probe on a repulsive wall reads what the wall carries (coupling/pressure_probes.hpp):
// still water 0.3 m deep, after 2 s of settling, side-wall probes in the lower half (z = 5,
// 10 and 15 cm) read rho0 g (d - z) within 5 % over 0.3 s (2, 4, 5 %). The fluid-pressure
// average that a probe on dynamic walls reads is 13-22 % low there (the push holds the
// second row too), and further off than the load at each of them: it is why the load is the
// probe's reading on these walls.
// Nearer the surface (z = 20, 25 cm: printed) the push, which does not fall with depth,
// holds the water off the wall and the load reads high (7-16 %). With the inverse-power
// resting profile (q^-4 - 1) the push follows the load, and the whole wall, 5-25 cm, reads
// within 5 % (measured 1.5 / 0.7 / 2.3 / 2.3 / 1.6 %; the fluid average 4-8 % high).
TEST(Repulsive, ProbesReadTheWallsLoadInStillWater) {
  const double d = 0.3;
  for (const int power : {0, 4}) {
    SCOPED_TRACE(power ? "q^-4 - 1" : "R-hat");
    cases::CaseConfig c = tank_case("repulsive_probes", "repulsive", d,
                                    {"time.settle=2.0", "time.settle_damping_time=0.5", "time.t_end=0.3", "probes.interval=0.01",
                                     "probes.points=[{name = \"S1\", x = 0.6, z = 0.05}, {name = \"S2\", x = 0.6, z = 0.1}, "
                                     "{name = \"S3\", x = 0.6, z = 0.15}, {name = \"S4\", x = 0.6, z = 0.2}, {name = \"S5\", x = 0.6, z = 0.25}]"});
    c.solver.repulsive_power = power;
    c.output.particles = false;
    c.coupling.grid.enabled = false;
    app::CaseRun run(c, {.threads = 2, .progress = false});
    const app::RunResult r = run.run();
    ASSERT_EQ(r.pressure.size(), 5u);
    const double rho0 = c.solver.rho0, g = c.solver.g;
    const std::vector<double> fluid_avg =
        coupling::probe_pressures(c.probes.probes, run.simulation().particles(), run.simulation().eos(), c.solver.kernel, c.solver.h);
    for (std::size_t k = 0; k < 5; ++k) {
      const analysis::Series& s = r.pressure[k];
      ASSERT_GE(s.size(), 25u);
      double mean = 0;
      for (double p : s.y) mean += p;
      mean /= s.size();
      const double p_ref = rho0 * g * (d - c.probes.probes[k].z);
      std::printf("  %s, %s: wall load %.3f, fluid average %.3f of rho0 g (d - z)\n", power ? "q^-4 - 1" : "R-hat",
                  c.probes.probes[k].name.c_str(), mean / p_ref, fluid_avg[k] / p_ref);
      if (power == 0 && c.probes.probes[k].z > 0.5 * d) continue;  // R-hat: the lower half only
      EXPECT_NEAR(mean / p_ref, 1.0, 0.05) << c.probes.probes[k].name;
      EXPECT_LT(std::abs(mean / p_ref - 1.0), std::abs(fluid_avg[k] / p_ref - 1.0)) << c.probes.probes[k].name;
    }
    EXPECT_EQ(r.lost, 0u);
  }
}

// A drop of one particle falling 5 cm onto a dry mDBC bed (10 mm, h = 1.72 dx, the flume's
// leapfrog and containment; 0.6 s). With no fluid neighbour its continuity-integrated density
// measures only its approach to the walls, which read that same density from their ghost
// nodes: without boundary.isolated_at_rest it bounces on that density spring, back up to the
// height it fell from (the swash's lone particles of sf05_breaking.md). With it the drop lies on the bed.
TEST(Mdbc, ALoneDropComesToRestOnADryBed) {
  struct Outcome { double rho_swing = 0, speed_end = 0, z_end_max = 0, kinetic_max = 0; std::int64_t rested = 0; };
  auto drop = [](bool at_rest) {
    const std::string toml =
        "[geometry]\ntank_length = 0.6\ntank_height = 0.5\n[[geometry.fluid]]\nx = [0.3, 0.31]\nz = [0.05, 0.06]\n"
        "[fluid]\nc0 = 18.26\n[sph]\ndx = 0.01\ndx_over_h = 0.58\nkernel = \"wendland\"\ndensity = \"fourtakas2019\"\n"
        "viscosity = \"laminar+sps\"\n[boundary]\ntype = \"mdbc\"\nlayers = 4\nisolated_at_rest = " +
        std::string(at_rest ? "true" : "false") + "\n[time]\nt_end = 0.6\ncfl = 0.3\nintegrator = \"leapfrog\"\n";
    const cases::CaseConfig c = cases::load_case(surfsph::testing::write_case("lone_drop", toml));
    cases::Scene scene = cases::build_scene(c);
    EXPECT_EQ(scene.fluid, 1u);
    sph::Simulation sim(c.solver, std::move(scene.particles), scene.box);
    const double rho0 = c.solver.rho0, g = c.solver.g, z0 = 0.055;
    Outcome o;
    while (sim.time() < c.t_end) {
      sim.step();
      const sph::Particles& P = sim.particles();
      for (std::size_t a = 0; a < P.size(); ++a) {
        if (P.kind[a] != sph::Kind::fluid) continue;
        const double speed = std::hypot(P.u[a], P.w[a]);
        if (sim.time() > 0.15) o.rho_swing = std::max(o.rho_swing, std::abs(P.rho[a] / rho0 - 1.0));
        o.kinetic_max = std::max(o.kinetic_max, 0.5 * speed * speed / (g * z0));  // in units of the fall's
        if (sim.time() > 0.4) o.z_end_max = std::max(o.z_end_max, P.z[a]);
        o.speed_end = speed;
      }
    }
    o.rested = sim.isolated_set_to_rest();
    return o;
  };
  const Outcome off = drop(false), on = drop(true);
  std::printf("  lone drop, isolated_at_rest off: density swing %.1f %%, kinetic max %.2f of the fall's, z after 0.4 s up to %.1f mm, "
              "speed at the end %.2f m/s\n", 100 * off.rho_swing, off.kinetic_max, 1e3 * off.z_end_max, off.speed_end);
  std::printf("  lone drop, isolated_at_rest on:  density swing %.1f %%, kinetic max %.2f of the fall's, z after 0.4 s up to %.1f mm, "
              "speed at the end %.2f m/s (%lld steps set to rest)\n", 100 * on.rho_swing, on.kinetic_max, 1e3 * on.z_end_max,
              on.speed_end, static_cast<long long>(on.rested));
  EXPECT_GT(off.z_end_max, 0.5 * 0.055);  // the spring this test exists for: it bounces back up to more than half its fall
  EXPECT_LT(on.kinetic_max, 1.02);       // never more than the fall gave it
  EXPECT_LT(on.z_end_max, 0.01);         // on the bed (its surface is z = 0), not bouncing
  EXPECT_LT(on.speed_end, 0.05);
  EXPECT_GT(on.rested, 0);
  EXPECT_EQ(off.rested, 0);
}
