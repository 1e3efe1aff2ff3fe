#include "cases/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "sph/eos_tait.hpp"

namespace surfsph::cases {

namespace {

using Vec = std::array<double, 2>;

// The tank outline, walked so that the fluid lies on its left: down the left wall, along
// the bed, up the right wall.
std::vector<Vec> outline(const Geometry& g) {
  std::vector<Vec> pts;
  pts.push_back({0.0, g.tank_height});
  for (const auto& p : g.bed) pts.push_back({p[0], p[1]});
  pts.push_back({g.tank_length, g.tank_height});
  return pts;
}

Vec left_normal(const Vec& a, const Vec& b) {
  const double dx = b[0] - a[0], dz = b[1] - a[1], l = std::hypot(dx, dz);
  return {-dz / l, dx / l};
}

Vec closest_on_segment(const Vec& p, const Vec& a, const Vec& b) {
  const double dx = b[0] - a[0], dz = b[1] - a[1];
  const double t = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dz) / (dx * dx + dz * dz), 0.0, 1.0);
  return {a[0] + t * dx, a[1] + t * dz};
}

double point_segment_distance(const Vec& p, const Vec& a, const Vec& b) {
  const Vec c = closest_on_segment(p, a, b);
  return std::hypot(p[0] - c[0], p[1] - c[1]);
}

double distance_to_outline(const Vec& p, const std::vector<Vec>& pts) {
  double d = 1e300;
  for (std::size_t i = 1; i < pts.size(); ++i) d = std::min(d, point_segment_distance(p, pts[i - 1], pts[i]));
  return d;
}

// The vector from a wall particle to its ghost node, its mirror image through the nearest
// point of the tank outline (mDBC, sph/boundary_mdbc_english2021.hpp): across a wall along
// its normal, and through the corner point beyond a corner, as English et al. (2021) do.
Vec ghost_offset(const Vec& p, const std::vector<Vec>& pts) {
  Vec best{0, 0};
  double d2 = 1e300;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec c = closest_on_segment(p, pts[i - 1], pts[i]);
    const double e2 = (c[0] - p[0]) * (c[0] - p[0]) + (c[1] - p[1]) * (c[1] - p[1]);
    if (e2 < d2) d2 = e2, best = {2.0 * (c[0] - p[0]), 2.0 * (c[1] - p[1])};
  }
  return best;
}

// Hydrostatic pressure at a wall particle: that of the water it holds up, taken at the
// nearest point of the tank interior (side walls outside [0, L] take the pressure of the
// fluid beside them); 0 under a dry bed, so a dry bed does not push the fluid away.
double hydrostatic_pressure(const Geometry& g, double rho0, double grav, double x, double z) {
  const double x_in = std::clamp(x, 0.0, g.tank_length);
  double p = 0;
  for (const auto& b : g.fluid)
    if (x_in >= b.x0 && x_in <= b.x1 && z < b.z1) p = std::max(p, rho0 * grav * (b.z1 - z));
  return p;
}

}  // namespace

Scene build_scene(const CaseConfig& c) {
  const Geometry& g = c.geometry;
  const sph::SolverConfig& s = c.solver;
  const double dx = s.dx;
  const sph::TaitEos eos(s.rho0, s.c0, s.gamma);
  Scene scene;
  sph::Particles& P = scene.particles;
  const std::vector<Vec> line = outline(g);

  // fluid: a dx lattice in each block, kept half a spacing from every wall
  std::set<std::pair<long long, long long>> taken;
  for (const auto& b : g.fluid) {
    const int nx = static_cast<int>(std::floor((b.x1 - b.x0) / dx + 1e-9));
    const int nz = static_cast<int>(std::floor((b.z1 - b.z0) / dx + 1e-9));
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nx; ++i) {
        const double x = b.x0 + (i + 0.5) * dx, z = b.z0 + (j + 0.5) * dx;
        if (z - g.bed_z(x) < 0) continue;
        if (distance_to_outline({x, z}, line) < 0.5 * dx - 1e-9) continue;
        // overlapping blocks: the first one wins
        if (!taken.insert({std::llround(x * 1e7), std::llround(z * 1e7)}).second) continue;
        // hydrostatic below the lattice's own top (the block's, when its height is a whole
        // number of spacings): a nominal top above the last row would start the water
        // compressed, and it would spring up (lattice_warnings)
        const double rho = eos.density(s.rho0 * s.g * (std::min(b.z1, b.z0 + nz * dx) - z));
        P.add(sph::Kind::fluid, x, z, rho * dx * dx, rho);
      }
  }
  scene.fluid = P.size();

  // Walls. Dynamic (and mDBC) ones: `wall_layers` layers of spacing dx outside the fluid.
  // Along horizontal and vertical segments they are the fluid's own lattice continued
  // through the wall (so wall and fluid rows line up and corners fill without gaps); along
  // inclined segments, lines offset by (k + 1/2) dx. Each carries the offset to its ghost
  // node in (nx, nz). Repulsive ones: one line on the wall at spacing Δb, carrying the
  // wall's unit normal.
  const bool dynamic = sph::wall_layers_like_fluid(s.wall);
  const int layers = dynamic ? g.wall_layers : 1;
  std::map<std::pair<long long, long long>, std::vector<Vec>> near;  // wall points by dx cell
  // `nrm`: the unit normal of a repulsive wall; dynamic walls take their ghost offset unless given
  auto add_wall = [&](double x, double z, const Vec& nrm, const Vec* ghost = nullptr) {
    const long long cx = std::llround(std::floor(x / dx)), cz = std::llround(std::floor(z / dx));
    for (long long i = cx - 1; i <= cx + 1; ++i)
      for (long long j = cz - 1; j <= cz + 1; ++j) {
        const auto it = near.find({i, j});
        if (it == near.end()) continue;
        for (const Vec& q : it->second)
          if (std::hypot(q[0] - x, q[1] - z) < 0.5 * (dynamic ? dx : s.wall_spacing)) return;  // taken
      }
    near[{cx, cz}].push_back({x, z});
    const double rho = dynamic ? eos.density(hydrostatic_pressure(g, s.rho0, s.g, x, z)) : s.rho0;
    const Vec geo = !dynamic ? nrm : ghost ? *ghost : ghost_offset({x, z}, line);
    P.add(sph::Kind::wall, x, z, rho * dx * dx, rho, geo[0], geo[1]);
  };
  for (std::size_t seg = 1; seg < line.size(); ++seg) {
    const Vec a = line[seg - 1], b = line[seg];
    const Vec nrm = left_normal(a, b);
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const Vec tan{(b[0] - a[0]) / len, (b[1] - a[1]) / len};
    const bool axis_aligned = std::abs(b[0] - a[0]) < 1e-12 || std::abs(b[1] - a[1]) < 1e-12;
    if (dynamic && axis_aligned) {
      const double depth = layers * dx;
      const int i0 = static_cast<int>(std::floor((std::min(a[0], b[0]) - depth) / dx)) - 1;
      const int i1 = static_cast<int>(std::ceil((std::max(a[0], b[0]) + depth) / dx)) + 1;
      const int j0 = static_cast<int>(std::floor((std::min(a[1], b[1]) - depth) / dx)) - 1;
      const int j1 = static_cast<int>(std::ceil((std::max(a[1], b[1]) + depth) / dx)) + 1;
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const double x = (i + 0.5) * dx, z = (j + 0.5) * dx;
          const double st = (x - a[0]) * tan[0] + (z - a[1]) * tan[1];
          const double sn = (x - a[0]) * nrm[0] + (z - a[1]) * nrm[1];
          if (sn < 0 && sn >= -depth && st >= -depth && st <= len + depth) add_wall(x, z, nrm);
        }
      continue;
    }
    for (int k = 0; k < layers; ++k) {
      const double off = dynamic ? (k + 0.5) * dx : 0.0;
      const double spacing = dynamic ? dx : s.wall_spacing;
      const int n = std::max(1, static_cast<int>(std::lround(len / spacing)));
      const double shift = dynamic && (k % 2 == 1) ? 0.5 : 0.0;  // stagger alternate layers
      for (int i = 0; i <= n; ++i) {
        const double t = (i + shift) / n;
        if (t > 1.0 + 1e-12) continue;
        add_wall(a[0] + t * (b[0] - a[0]) - off * nrm[0], a[1] + t * (b[1] - a[1]) - off * nrm[1], nrm);
      }
    }
  }
  // A piston wavemaker: the left wall above the bed is the paddle (its particles move), and
  // the bed runs on behind it as far as the paddle retreats, so no fluid follows it into a gap.
  // Dynamic walls lie behind x = 0 in layers; a repulsive paddle is the one line on x = 0, and
  // the bed behind it continues that wall's own line (at z_bed0, spacing Δb).
  if (c.wavemaker.enabled) {
    const double z_bed0 = g.bed_z(0.0);
    const double on_paddle = dynamic ? 0.0 : 0.25 * s.wall_spacing;  // x below this (and above the bed) moves
    for (std::size_t a = scene.fluid; a < P.size(); ++a)
      if (P.x[a] < on_paddle && P.z[a] > z_bed0 + 1e-9) P.moving[a] = 1;
    if (dynamic) {
      // the bed under the paddle's corner is bed the paddle slides over: its ghosts mirror
      // across the bed line, not through the corner point (which moves with the paddle)
      for (std::size_t a = scene.fluid; a < P.size(); ++a)
        if (P.x[a] < 0.0 && P.z[a] < z_bed0) { P.nx[a] = 0.0; P.nz[a] = 2.0 * (z_bed0 - P.z[a]); }
      const int n_back = static_cast<int>(std::ceil((g.paddle_reach + dx) / dx)) + layers;
      for (int k = 0; k < layers; ++k)
        for (int i = 0; i < n_back; ++i) {
          const Vec up{0.0, 2.0 * (k + 0.5) * dx};  // the bed behind the paddle: mirrored across it
          add_wall(-(i + 0.5) * dx, z_bed0 - (k + 0.5) * dx, {0.0, 1.0}, &up);
        }
    } else {
      const int n_back = static_cast<int>(std::ceil((g.paddle_reach + 2.0 * dx) / s.wall_spacing));
      for (int i = 1; i <= n_back; ++i) add_wall(-i * s.wall_spacing, z_bed0, {0.0, 1.0});
    }
  }
  scene.walls = P.size() - scene.fluid;

  const double margin = (layers + 2) * dx + g.paddle_reach;
  const double bed_min = g.bed_min();
  // open top: splashes may rise well above the tank before falling back in
  scene.box = {-margin, bed_min - margin, g.tank_length + margin, bed_min + 2.0 * g.tank_height + 1.0};
  return scene;
}

std::size_t count_outside_tank(const sph::Particles& P, const Geometry& g) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.kind[a] == sph::Kind::lost) { ++n; continue; }
    if (P.kind[a] != sph::Kind::fluid) continue;
    if (P.x[a] < -g.paddle_reach || P.x[a] > g.tank_length || P.z[a] < g.bed_z(P.x[a])) ++n;
  }
  return n;
}

std::vector<std::string> lattice_warnings(const CaseConfig& c) {
  std::vector<std::string> w;
  const double dx = c.solver.dx;
  for (std::size_t k = 0; k < c.geometry.fluid.size(); ++k) {
    const FluidBlock& b = c.geometry.fluid[k];
    const std::pair<const char*, std::array<double, 2>> sides[] = {{"height", {b.z0, b.z1}}, {"length", {b.x0, b.x1}}};
    for (const auto& [what, span] : sides) {
      const double n = (span[1] - span[0]) / dx, whole = std::floor(n + 1e-9);
      if (n - whole < 1e-6) continue;
      // a block whose far end lies under the bed (a flume's water running up a beach) leaves no gap
      if (what[0] == 'l' && c.geometry.bed_z(std::min(b.x1, c.geometry.tank_length)) >= b.z1) continue;
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "geometry.fluid[%zu]: its %s, %.6g m, is not a whole number of spacings dx = %.6g m: the particles fill "
                    "%.0f of them, to %s = %.6g m, %.3g m short of the block's edge",
                    k, what, span[1] - span[0], dx, whole, what[0] == 'h' ? "z" : "x", span[0] + whole * dx,
                    span[1] - span[0] - whole * dx);
      w.push_back(msg);
    }
  }
  return w;
}

std::vector<std::string> wall_warnings(const CaseConfig& c) {
  std::vector<std::string> w;
  const sph::SolverConfig& s = c.solver;
  if (!sph::wall_layers_like_fluid(s.wall)) return w;
  // the fluid's first row, dx/2 from the wall line, sees wall rows at dx, 2 dx, ...: beyond the
  // last one its support holds nothing, and the wall pushes less than the fluid it replaces
  const double support = 2.0 * s.h, reach = (c.geometry.wall_layers + 1) * s.dx;
  if (reach >= support - 1e-9 * s.dx) return w;
  char msg[320];
  std::snprintf(msg, sizeof msg,
                "boundary.layers = %d: the wall is thinner than the kernel's support (2h = %.3g dx): the fluid next to it sees "
                "a truncated wall and can leak through it; use layers >= %d",
                c.geometry.wall_layers, support / s.dx, static_cast<int>(std::ceil(support / s.dx - 1.0 - 1e-9)));
  w.push_back(msg);
  return w;
}

}  // namespace surfsph::cases
